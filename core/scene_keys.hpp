// The scene keys as the parser reads them (type, value used, allowed range): the source of
// scene["key"] in Python and of `granflux scene --keys`, so that the reference cannot drift from
// the parser.
#pragma once
#include <string>
#include <variant>
#include <vector>

namespace granflux {

// One key as the parser read it: its type, the value used (the default when absent) and what is
// allowed.
using KeyValue =
    std::variant<bool, long, double, std::string, std::vector<std::string>, std::vector<long>>;
struct KeyRecord {
  std::string key, type, allowed;
  KeyValue value, fallback;  // the value used; the default when the key is absent
  bool given = false;
};
// While a KeyLog is alive on a thread, every TableReader (context "scene") records the keys it
// reads.
class KeyLog {
 public:
  KeyLog();
  ~KeyLog();
  KeyLog(const KeyLog&) = delete;
  KeyLog& operator=(const KeyLog&) = delete;
  static KeyLog* active();
  void record(const std::string& key, KeyValue value, KeyValue fallback, bool given);
  void allow(const std::string& key, const std::string& allowed);  // the range, once known
  std::vector<KeyRecord> take() { return std::move(records_); }

 private:
  std::vector<KeyRecord> records_;
  KeyLog* outer_;
};
const char* key_type_name(const KeyValue& v);

}  // namespace granflux
