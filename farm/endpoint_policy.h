#pragma once
// Secure by default: a farm socket that other machines can reach carries
// scenes and tiles, so it is encrypted and authenticated (CURVE) unless the
// user says, by name, that the network is trusted (--insecure).
#include <string>

namespace reyes::farm {

// True for endpoints only this machine can reach: ipc:// and inproc://, and
// tcp:// on a loopback address (127.0.0.0/8, ::1, localhost, the lo
// interface). "tcp://*:7700" and every host name are not.
bool isLoopbackEndpoint(const std::string& endpoint);

// Why `endpoint` may not be used, or "" when it may: a non-loopback endpoint
// needs CURVE keys or an explicit --insecure. `program` and `option` name the
// command and the option in the message ("reyes-dispatch", "--listen").
std::string endpointRefusal(const std::string& program, const std::string& option, const std::string& endpoint,
                            bool haveCurveKeys, bool insecure);

}  // namespace reyes::farm
