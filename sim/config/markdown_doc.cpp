#include "markdown_doc.hpp"

#include "sim/config/written_number.hpp"

namespace magsim::config {
namespace {

std::string Written(const double* v, std::size_t n, double to_si) {
  bool same = true;
  for (std::size_t i = 1; i < n; ++i) same = same && v[i] == v[0];
  if (same && n > 1) return n == 3 ? "[" + WrittenNumber(v[0], to_si) + " ×3]" : WrittenNumber(v[0], to_si) + " (all)";
  std::string text = "[";
  for (std::size_t i = 0; i < n; ++i) text += (i ? ", " : "") + WrittenNumber(v[i], to_si);
  return text + "]";
}

std::string WithUnit(const std::string& text, std::string_view unit) {
  return unit.empty() ? text : text + " " + std::string(unit);
}

// Markdown table cells: a '|' would end the cell.
std::string Cell(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') out += "\\|";
    else out += ch;
  }
  return out;
}

}  // namespace

void MarkdownDoc::AddRow(const std::string& key, std::string default_text, std::string accepted, std::string doc) {
  for (const std::string& c : conditions_) doc += " (with `" + c + "`)";
  rows_.push_back({prefix_ + key, std::move(default_text), std::move(accepted), std::move(doc)});
}

std::string MarkdownDoc::Table(const std::vector<Row>& rows) {
  std::string t = "| key | default | accepted | meaning |\n|---|---|---|---|\n";
  for (const Row& r : rows) {
    t += "| `" + Cell(r.key) + "` | " + Cell(r.default_text) + " | " + Cell(r.accepted) + " | " + Cell(r.doc) + " |\n";
  }
  return t;
}

void MarkdownDoc::operator()(const schema::NumberField& f) {
  Add(f, WithUnit(WrittenNumber(*f.value, f.unit.to_si), f.unit.text), f.range.Text(f.unit.text));
}
void MarkdownDoc::operator()(const schema::Vector3Field& f) {
  Add(f, WithUnit(Written(f.value->data(), 3, f.unit.to_si), f.unit.text), "3 numbers, each " + f.range.Text(f.unit.text));
}
void MarkdownDoc::operator()(const schema::NumberOrVector3Field& f) {
  Add(f, WithUnit(Written(f.value->data(), 3, f.unit.to_si), f.unit.text),
      "one number or a list of 3 (x, y, z), each " + f.range.Text(f.unit.text));
}
void MarkdownDoc::operator()(const schema::Matrix3Field& f) {
  Add(f, WithUnit(Written(f.value->data(), 9, f.unit.to_si), f.unit.text),
      "3 rows of 3 numbers, or the diagonal as 3 numbers; each " + f.range.Text(f.unit.text));
}
void MarkdownDoc::operator()(const schema::IntegerField& f) {
  Add(f, std::to_string(*f.value), "an integer within [" + std::to_string(f.lo) + ", " + std::to_string(f.hi) + "]");
}
void MarkdownDoc::operator()(const schema::Unsigned64Field& f) {
  Add(f, std::to_string(*f.value), "a whole number 0 … 2⁶⁴ − 1");
}
void MarkdownDoc::operator()(const schema::BoolField& f) { Add(f, *f.value ? "true" : "false", "true or false"); }
void MarkdownDoc::operator()(const schema::StringField& f) {
  Add(f, f.value->empty() ? "\"\"" : "`" + *f.value + "`",
      f.word ? "a word of letters, digits, _ or -" : f.path ? "a file path (relative to the configuration file)" : "text");
}
void MarkdownDoc::operator()(const schema::StringsField& f) {
  Add(f, "—", "a list of " + std::to_string(f.count) + " strings");
}
void MarkdownDoc::operator()(const schema::TimeField& f) {
  Add(f, f.text->empty() ? "—" : *f.text, "UTC ISO-8601, e.g. `2016-01-01T00:00:00Z`");
}
void MarkdownDoc::operator()(const schema::AxesField& f) {
  std::string axes;
  for (std::size_t i = 0; i < 3; ++i) {
    if ((*f.value)[i]) axes += std::string(axes.empty() ? "" : ", ") + static_cast<char>('x' + i);
  }
  Add(f, "[" + axes + "]", "a list of x, y, z (each at most once)");
}
void MarkdownDoc::operator()(const schema::NumberOrKeywordField& f) {
  Add(f, *f.is_keyword ? std::string(f.keyword) : WithUnit(WrittenNumber(*f.value, f.unit.to_si), f.unit.text),
      f.range.Text(f.unit.text) + ", or `" + std::string(f.keyword) + "`");
}

}  // namespace magsim::config
