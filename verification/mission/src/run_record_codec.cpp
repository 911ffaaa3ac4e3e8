#include "trady/verification/run_record_codec.hpp"

#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>
#include "trady/automata/text_format.hpp"

namespace trady {
namespace {

constexpr char kNone[] = "-";  // an absent optional or an empty string

std::string text(const std::string& s) { return s.empty() ? kNone : s; }
std::string optional(const std::optional<double>& v) { return v ? format_number(*v) : kNone; }

class Fields {
 public:
  Fields(const std::string& line, std::size_t line_number) : line_number_(line_number) {
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, '\t');) fields_.push_back(f);
  }
  std::string next() {
    if (i_ >= fields_.size()) fail("too few fields");
    return fields_[i_++];
  }
  double real() {
    const std::string f = next();
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(f, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != f.size()) fail("'" + f + "' is not a number");
    return v;
  }
  std::string word() {
    const std::string f = next();
    return f == kNone ? std::string() : f;
  }
  std::optional<double> maybe() {
    if (i_ < fields_.size() && fields_[i_] == kNone) {
      ++i_;
      return std::nullopt;
    }
    return real();
  }
  void done() const {
    if (i_ != fields_.size()) fail("too many fields");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("decode_records: line " + std::to_string(line_number_) + ": " + what);
  }

 private:
  std::vector<std::string> fields_;
  std::size_t i_ = 0;
  std::size_t line_number_;
};

}  // namespace

std::string encode_records(const std::vector<RunRecord>& records) {
  std::string out;
  for (const RunRecord& r : records) {
    const DrawnParameters& p = r.parameters;
    std::vector<std::string> f = {std::to_string(r.index), std::to_string(r.seed)};
    for (int k = 0; k < 3; ++k) f.push_back(format_number(p.male_offset_m[k]));
    for (double v : {p.gust_sigma_scale, p.noise_scale, p.female_mass_scale, p.male_mass_scale, p.female_inertia_scale,
                     p.male_inertia_scale}) {
      f.push_back(format_number(v));
    }
    for (int k = 0; k < 4; ++k) f.push_back(format_number(p.female_efficiency[k]));
    for (int k = 0; k < 4; ++k) f.push_back(format_number(p.male_efficiency[k]));
    f.push_back(format_number(p.interaction_gain_scale));
    for (const std::string* s : {&r.outcome, &r.abort_cause, &r.abort_from, &r.last_location, &r.status}) {
      f.push_back(text(*s));
    }
    f.push_back(r.assembled ? "1" : "0");
    f.push_back(r.disassembled ? "1" : "0");
    f.push_back(optional(r.docking_duration_s));
    f.push_back(std::to_string(r.alignment_retries));
    f.push_back(std::to_string(r.docking_retries));
    f.push_back(optional(r.docking_switch_excursion_m));
    f.push_back(optional(r.undocking_switch_excursion_m));
    f.push_back(format_number(r.simulated_s));
    f.push_back(format_number(r.wall_time_s));
    for (std::size_t k = 0; k < f.size(); ++k) out += (k ? "\t" : "") + f[k];
    out += '\n';
  }
  return out;
}

std::vector<RunRecord> decode_records(const std::string& text_in) {
  std::vector<RunRecord> records;
  std::istringstream in(text_in);
  std::size_t line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (line.empty()) continue;
    Fields f(line, line_number);
    RunRecord r;
    r.index = static_cast<long>(f.real());
    r.seed = std::stoull(f.next());
    DrawnParameters& p = r.parameters;
    for (int k = 0; k < 3; ++k) p.male_offset_m[k] = f.real();
    for (double* v : {&p.gust_sigma_scale, &p.noise_scale, &p.female_mass_scale, &p.male_mass_scale,
                      &p.female_inertia_scale, &p.male_inertia_scale}) {
      *v = f.real();
    }
    for (int k = 0; k < 4; ++k) p.female_efficiency[k] = f.real();
    for (int k = 0; k < 4; ++k) p.male_efficiency[k] = f.real();
    p.interaction_gain_scale = f.real();
    for (std::string* s : {&r.outcome, &r.abort_cause, &r.abort_from, &r.last_location, &r.status}) *s = f.word();
    r.assembled = f.next() == "1";
    r.disassembled = f.next() == "1";
    r.docking_duration_s = f.maybe();
    r.alignment_retries = static_cast<int>(f.real());
    r.docking_retries = static_cast<int>(f.real());
    r.docking_switch_excursion_m = f.maybe();
    r.undocking_switch_excursion_m = f.maybe();
    r.simulated_s = f.real();
    r.wall_time_s = f.real();
    f.done();
    records.push_back(std::move(r));
  }
  return records;
}

}  // namespace trady
