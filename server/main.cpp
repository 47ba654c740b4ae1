// reyes-server: a render server. Connects to a dispatcher, announces itself
// and renders the buckets it is asked for, across scenes and frames, until
// killed. Any number may join or leave at any time.
#include <CLI/CLI.hpp>
#include <iostream>

#include "farm/endpoint_policy.h"
#include "server/batch_scheduling.h"
#include "server/render_server.h"

int main(int argc, char** argv) {
  CLI::App app{"reyes-server: render buckets for a reyes-dispatch farm"};
  reyes::farm::ServerOptions options;
  app.add_option("--connect", options.endpoint, "the dispatcher, e.g. tcp://dispatcher-host:7700")->required();
  app.add_option("--threads", options.threads, "render threads (default: all cores)")->check(CLI::Range(0, 1024));
  app.add_option("--curve-keys", options.curveKeysDir,
                 "encrypt and authenticate with CURVE: DIR holds server.key, server.key_secret, dispatcher.key");
  bool insecure = false;
  app.add_flag("--insecure", insecure,
               "allow connecting to a dispatcher on another machine without --curve-keys (a trusted network)");
  app.add_option("--heartbeat", options.heartbeatSeconds, "seconds between heartbeats")->check(CLI::Range(0.01, 60.0));
  app.add_option("--dispatcher-timeout", options.dispatcherTimeout,
                 "seconds without word from the dispatcher before saying hello again");
  app.add_option("--max-scene-bytes", options.maxSceneBytes, "refuse scenes larger than this");
  app.add_option("--max-array-bytes", options.maxArrayBytes,
                 "refuse a request whose arrays and values take more memory than this (default 1G; K, M, G suffixes)")
      ->transform(CLI::AsSizeValue(false));
  app.add_option("--texture-cache-bytes", options.textureCacheBytes,
                 "keep the host's cache of shipped textures within this, least recently used out first (default 8G; "
                 "K, M, G suffixes)")
      ->transform(CLI::AsSizeValue(false));
  app.add_option("--protocol-version", options.protocolVersion, "speak this protocol version (for tests)")->group("");
  app.add_option("--fail-buckets", options.failBuckets, "fail to render these buckets (for tests)")
      ->delimiter(',')
      ->group("");
  bool normalScheduling = false;
  app.add_flag("--normal-scheduling", normalScheduling,
               "keep the scheduling the server was started with (default: batch work, SCHED_BATCH with a 100 ms time "
               "slice)");
  app.add_flag("-q,--quiet", options.quiet, "print errors only");
  CLI11_PARSE(app, argc, argv);
  if (const std::string why = reyes::farm::endpointRefusal("reyes-server", "--connect", options.endpoint,
                                                          !options.curveKeysDir.empty(), insecure);
      !why.empty()) {
    std::cerr << why << "\n";
    return 2;
  }
  if (!normalScheduling) {
    const reyes::farm::BatchScheduling batch = reyes::farm::scheduleAsBatchWork();
    if (!batch.batch && !options.quiet)
      std::cerr << "reyes-server: not scheduled as batch work (" << batch.error << ")\n";
  }
  return reyes::farm::runRenderServer(options);
}
