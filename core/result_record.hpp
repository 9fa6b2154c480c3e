// The results a command reports, each listed once with its name, value, units and description, and
// emitted from that one list as JSON (--json), HDF5 attributes and the text summary.
#pragma once
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <variant>
#include <vector>

namespace granflux {

class H5File;

using ResultValue = std::variant<bool, long, double, std::string, std::vector<double>>;

struct ResultItem {
  std::string name;  // JSON key and HDF5 attribute; a dotted name ("parts.T") nests in JSON
  ResultValue value;
  std::string units, description;  // description: the label of the text summary
  std::string h5_name;             // attribute name when it differs from name
  bool in_h5 = true;
  bool in_json = true;
  bool in_text = true;
};

class ResultRecord {
 public:
  ResultItem& add(std::string name, ResultValue value, std::string units = "",
                  std::string description = "");
  const std::vector<ResultItem>& items() const { return items_; }
  const ResultItem* find(const std::string& name) const;
  double number(const std::string& name) const;  // bool, long or double; NaN when absent

  nlohmann::json json() const;
  // Scalars and strings as attributes of `group` (bools as 0/1); lists are not written.
  void write_attributes(H5File& file, const std::string& group) const;
  // One "  description  value units" line per item.
  std::string text() const;

 private:
  std::vector<ResultItem> items_;
};

}  // namespace granflux
