// A small streaming JSON writer: enough for the replay page's metadata, with the escaping an
// HTML <script> block needs ('<' is written as \u003c, so no "</script>" can appear).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace medea {

class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(std::string_view key);
  JsonWriter& String(std::string_view value);
  // Shortest round-trip text; NaN and infinities (not JSON) are written as null.
  JsonWriter& Number(double value);
  JsonWriter& Integer(std::int64_t value);
  JsonWriter& Bool(bool value);
  JsonWriter& Null();
  // A JSON value written elsewhere, inserted as is.
  JsonWriter& Raw(std::string_view json);

  const std::string& text() const { return out_; }

 private:
  void BeforeValue();

  std::string out_;
  // Per open container: whether it already has an element.
  std::vector<bool> has_element_;
  bool after_key_ = false;
};

}  // namespace medea
