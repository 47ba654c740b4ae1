// reyes-dispatch: renders a RIB across render servers. Ships the scene,
// hands out buckets, assembles the tiles and writes the images the reyes
// command would write, bit for bit.
#include <CLI/CLI.hpp>
#include <iostream>

#include "dispatcher/farm_dispatcher.h"
#include "dispatcher/huge_page_heap.h"
#include "farm/endpoint_policy.h"

int main(int argc, char** argv) {
  CLI::App app{"reyes-dispatch: render a RIB scene on a farm of reyes-server processes"};
  reyes::farm::DispatchOptions o;
  int minServers = -1;
  int serverThreads = -1;
  app.add_option("scene", o.input, "RIB file to render ('-' reads standard input)")->required();
  app.add_option("-o,--output", o.output, "write the image here instead of the Display's file (.exr .tif .png)");
  app.add_option("--local", o.localServers, "start N reyes-server processes on this machine")
      ->check(CLI::Range(0, 256));
  app.add_option("--server-threads", serverThreads, "threads of each --local server (default 1)")
      ->check(CLI::Range(1, 1024));
  app.add_option("--listen", o.listen, "endpoint remote servers connect to, e.g. tcp://*:7700");
  app.add_option("--min-servers", minServers,
                 "wait for this many servers before rendering (default 1, or N with --local)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--heartbeat-timeout", o.heartbeatTimeout,
                 "seconds of silence after which a server's buckets go to the others (default 5)")
      ->check(CLI::Range(0.2, 3600.0));
  app.add_option("--server-timeout", o.serverTimeout,
                 "seconds to wait for servers when none is connected, then fail (default 60)")
      ->check(CLI::Range(0.1, 1e6));
  app.add_flag("--resume", o.resume, "continue a frame from the journal of a killed run");
  app.add_option("--journal", o.journalPath, "journal of finished tiles (default: OUTPUT.journal or SCENE.journal)");
  app.add_option("--curve-keys", o.curveKeysDir,
                 "encrypt and authenticate with CURVE: DIR holds dispatcher.key, dispatcher.key_secret, servers/*.key");
  bool insecure = false;
  app.add_flag("--insecure", insecure,
               "allow a --listen endpoint other machines can reach without --curve-keys (a trusted network)");
  app.add_flag("--sync", o.syncImages,
               "flush each image to the disk before it replaces its file, so it survives a power cut (10-30 ms per image)");
  app.add_flag("--progress", o.progress, "show a progress bar on stderr");
  app.add_option("--stats", o.statsPath, "write farm statistics to this JSON file");
  app.add_option("--max-array-bytes", o.maxArrayBytes,
                 "refuse a request whose arrays and values take more memory than this, here and in --local servers "
                 "(default 1G; K, M, G suffixes)")
      ->transform(CLI::AsSizeValue(false));
  app.add_flag("-q,--quiet", o.quiet, "print errors only");
  CLI11_PARSE(app, argc, argv);
  if (o.localServers == 0 && o.listen.empty()) o.listen = "tcp://*:7700";
  if (const std::string why = reyes::farm::endpointRefusal("reyes-dispatch", "--listen", o.listen,
                                                          !o.curveKeysDir.empty(), insecure);
      !o.listen.empty() && !why.empty()) {
    std::cerr << why << "\n";
    return 2;
  }
  o.serverThreads = serverThreads > 0 ? serverThreads : 1;
  // Worth a second start (5 ms) from two servers on; one malloc arena
  // suits servers of one thread (the default), not more.
  if (o.localServers >= 2 && o.serverThreads == 1) reyes::farm::restartWithHugePageHeap(argv);
  o.minServers = minServers > 0 ? minServers : std::max(1, o.localServers);
  return reyes::farm::runDispatch(o);
}
