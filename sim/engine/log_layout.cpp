#include "log_layout.hpp"

namespace magsim {

std::size_t LogLayout::Add(std::string name, double scale) {
  numeric_.push_back({std::move(name), scale});
  return numeric_.size() - 1;
}

std::size_t LogLayout::AddXyz(const std::string& prefix, const std::string& suffix, double scale) {
  const std::size_t first = Add(prefix + "_x" + suffix, scale);
  Add(prefix + "_y" + suffix, scale);
  Add(prefix + "_z" + suffix, scale);
  return first;
}

void LogLayout::SetText(std::string name, std::vector<std::string> values) {
  text_name_ = std::move(name);
  text_values_ = std::move(values);
}

std::string LogLayout::Header() const {
  std::string h;
  for (const LogColumn& c : numeric_) h += (h.empty() ? "" : ",") + c.name;
  if (has_text()) h += (h.empty() ? "" : ",") + text_name_;
  return h + "\n";
}

std::size_t LogLayout::Find(const std::string& name) const {
  for (std::size_t i = 0; i < numeric_.size(); ++i) {
    if (numeric_[i].name == name) return i;
  }
  return has_text() && name == text_name_ ? numeric_.size() : static_cast<std::size_t>(-1);
}

}  // namespace magsim
