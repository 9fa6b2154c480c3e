// ResultRecord (see result_record.hpp).
#include "core/result_record.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/h5file.hpp"

namespace granflux {

ResultItem& ResultRecord::add(std::string name, ResultValue value, std::string units,
                              std::string description) {
  items_.push_back({std::move(name),
                    std::move(value),
                    std::move(units),
                    std::move(description),
                    {},
                    true,
                    true,
                    true});
  return items_.back();
}

const ResultItem* ResultRecord::find(const std::string& name) const {
  for (const auto& i : items_)
    if (i.name == name) return &i;
  return nullptr;
}

double ResultRecord::number(const std::string& name) const {
  const ResultItem* i = find(name);
  if (!i) return std::numeric_limits<double>::quiet_NaN();
  if (auto d = std::get_if<double>(&i->value)) return *d;
  if (auto l = std::get_if<long>(&i->value)) return static_cast<double>(*l);
  if (auto b = std::get_if<bool>(&i->value)) return *b ? 1.0 : 0.0;
  return std::numeric_limits<double>::quiet_NaN();
}

nlohmann::json ResultRecord::json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& i : items_) {
    if (!i.in_json) continue;
    nlohmann::json* at = &j;
    std::string rest = i.name;
    for (size_t dot; (dot = rest.find('.')) != std::string::npos; rest = rest.substr(dot + 1))
      at = &(*at)[rest.substr(0, dot)];
    std::visit([&](const auto& v) { (*at)[rest] = v; }, i.value);
  }
  return j;
}

void ResultRecord::write_attributes(H5File& f, const std::string& group) const {
  for (const auto& i : items_) {
    if (!i.in_h5) continue;
    const std::string name = i.h5_name.empty() ? i.name : i.h5_name;
    if (auto d = std::get_if<double>(&i.value))
      f.attr(group, name, *d);
    else if (auto l = std::get_if<long>(&i.value))
      f.attr(group, name, *l);
    else if (auto b = std::get_if<bool>(&i.value))
      f.attr(group, name, static_cast<long>(*b));
    else if (auto s = std::get_if<std::string>(&i.value))
      f.attr(group, name, *s);
  }
}

std::string ResultRecord::text() const {
  std::string out;
  for (const auto& i : items_) {
    if (!i.in_text) continue;
    std::string v;
    if (auto d = std::get_if<double>(&i.value))
      v = fmt::format("{:.8g}", *d);
    else if (auto l = std::get_if<long>(&i.value))
      v = fmt::format("{}", *l);
    else if (auto b = std::get_if<bool>(&i.value))
      v = *b ? "yes" : "no";
    else if (auto s = std::get_if<std::string>(&i.value))
      v = *s;
    else
      continue;
    const std::string label = i.description.empty() ? i.name : i.description;
    out += fmt::format("  {:<36} {}{}\n", label, v,
                       i.units.empty() || i.units == "1" ? "" : " " + i.units);
  }
  return out;
}

}  // namespace granflux
