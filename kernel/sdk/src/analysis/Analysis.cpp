// Out-of-line destructors of the analysis interfaces (their typeinfo is emitted once, here)
// and the progress helpers.
#include "whirl/analysis/Analysis.hpp"

namespace whirl {

AnalysisSystem::~AnalysisSystem() = default;
Analysis::~Analysis() = default;
Progress::~Progress() = default;

namespace {
class Silent final : public Progress {
 public:
  void begin(const std::string&, std::size_t) override {}
  void update(std::size_t, std::size_t) override {}
  void end() override {}
};
}  // namespace

std::string figureName(const std::string& base, const Table& table) {
  const auto at = table.name.find('@');
  return at == std::string::npos ? base : base + table.name.substr(at);
}

Progress& silentProgress() {
  static Silent s;
  return s;
}

ProgressTask::ProgressTask(Progress& p, const std::string& label, std::size_t total) : p_(p), total_(total) {
  p_.begin(label, total);
}

ProgressTask::~ProgressTask() { p_.end(); }

void ProgressTask::step() { p_.update(++done_, total_); }

std::function<void(std::size_t, std::size_t)> ProgressTask::callback() {
  return [this](std::size_t done, std::size_t total) {
    done_ = done;
    total_ = total;
    p_.update(done, total);
  };
}

}  // namespace whirl
