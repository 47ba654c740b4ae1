// reyes-keygen DIR NAME: makes a CURVE key pair for the farm, DIR/NAME.key
// (public, give it to the other side) and DIR/NAME.key_secret (keep it).
#include <iostream>

#include "farm/curve_keys.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: reyes-keygen DIR NAME   (writes DIR/NAME.key and DIR/NAME.key_secret)\n";
    return 2;
  }
  try {
    if (!reyes::farm::curveAvailable()) {
      std::cerr << "reyes-keygen: this libzmq was built without CURVE support\n";
      return 1;
    }
    reyes::farm::writeCurveKeyPair(argv[1], argv[2], reyes::farm::generateCurveKeyPair());
    std::cout << argv[1] << "/" << argv[2] << ".key\n" << argv[1] << "/" << argv[2] << ".key_secret\n";
  } catch (const std::exception& e) {
    std::cerr << "reyes-keygen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
