#include "core/util/diagnostics.h"

#include <algorithm>

#include "core/util/quote.h"

namespace reyes {

namespace {
const char* severityName(Severity s) {
  switch (s) {
    case Severity::Info: return "info";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
    case Severity::Severe: return "severe error";
  }
  return "error";
}
}  // namespace

std::string Diagnostic::format() const {
  std::string out;
  if (loc.file) out += loc.toString() + ": ";
  out += severityName(severity);
  out += ": ";
  if (!request.empty()) out += clipped(request) + ": ";
  out += message;
  for (auto from = loc.includedFrom; from; from = from->includedFrom)
    out += "\n  included from " + from->toString();
  return out;
}

RibError::RibError(FileLoc loc, std::string request, std::string message, Severity severity)
    : std::runtime_error(message), diagnostic_{severity, std::move(loc), std::move(request), message} {}

void DiagnosticSink::report(Diagnostic d) {
  std::lock_guard lock(mutex_);
  if (handler_) handler_(d);
  diagnostics_.push_back(std::move(d));
}

void DiagnosticSink::error(const FileLoc& loc, const std::string& request, const std::string& message) {
  report({Severity::Error, loc, request, message});
}

void DiagnosticSink::warning(const FileLoc& loc, const std::string& request, const std::string& message) {
  report({Severity::Warning, loc, request, message});
}

void DiagnosticSink::warnOnce(const std::string& key, const FileLoc& loc, const std::string& request,
                              const std::string& message) {
  {
    std::lock_guard lock(mutex_);
    if (std::find(onceKeys_.begin(), onceKeys_.end(), key) != onceKeys_.end()) return;
    onceKeys_.push_back(key);
  }
  warning(loc, request, message);
}

int DiagnosticSink::errorCount() const {
  std::lock_guard lock(mutex_);
  return int(std::count_if(diagnostics_.begin(), diagnostics_.end(),
                           [](const Diagnostic& d) { return d.severity >= Severity::Error; }));
}

int DiagnosticSink::warningCount() const {
  std::lock_guard lock(mutex_);
  return int(std::count_if(diagnostics_.begin(), diagnostics_.end(),
                           [](const Diagnostic& d) { return d.severity == Severity::Warning; }));
}

std::vector<Diagnostic> DiagnosticSink::all() const {
  std::lock_guard lock(mutex_);
  return diagnostics_;
}

}  // namespace reyes
