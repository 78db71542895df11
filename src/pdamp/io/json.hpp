#pragma once
// A small JSON writer for summaries and manifests (objects, arrays, numbers, strings, booleans).
#include <string>
#include <string_view>

namespace pdamp::io {

class JsonWriter {
 public:
  JsonWriter& begin_object(std::string_view key = {});
  JsonWriter& end_object();
  JsonWriter& begin_array(std::string_view key = {});
  JsonWriter& end_array();
  JsonWriter& value(std::string_view key, double v);
  JsonWriter& value(std::string_view key, long long v);
  JsonWriter& value(std::string_view key, std::size_t v) { return value(key, static_cast<long long>(v)); }
  JsonWriter& value(std::string_view key, int v) { return value(key, static_cast<long long>(v)); }
  JsonWriter& value(std::string_view key, bool v);
  JsonWriter& value(std::string_view key, std::string_view v);
  JsonWriter& value(std::string_view key, const char* v) { return value(key, std::string_view(v)); }
  const std::string& str() const { return out_; }
  static std::string escape(std::string_view s);

 private:
  void key(std::string_view k);
  void new_line();
  std::string out_;
  int depth_ = 0;
  bool first_ = true;
};

}  // namespace pdamp::io
