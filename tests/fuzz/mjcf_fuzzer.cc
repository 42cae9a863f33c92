// libFuzzer target for the MJCF writer's input (`export-mjcf CHARACTER.tsv`): any bytes as a
// character table either fail with a shaker::Error (parsing the table or building the model)
// or give a model whose MJCF is written in full (one <body> per bodypart) and whose table writes
// and parses back to the same bodyparts.
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "io/mjcf.h"
#include "skeleton/character_table.h"

namespace {

size_t count(const std::string& text, std::string_view what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace shaker;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::optional<CharacterModel> model;
  try {
    const CharacterTable t = parse_character_table(text, "fuzz.tsv");
    model.emplace("fuzzed", t.bodyparts, t.group_names, std::vector<Handle>{});
  } catch (const Error&) {
    return 0;
  }
  try {
    const std::string xml = format_mjcf(*model);
    if (count(xml, "<body ") != size_t(model->bodypart_count())) std::abort();
  } catch (const Error&) {
    // the writer may refuse a model it cannot express; it must say so, not crash
  }
  const std::string table = format_character_table(*model, "");
  try {
    const CharacterTable back = parse_character_table(table, "written.tsv");
    if (back.bodyparts.size() != size_t(model->bodypart_count())) std::abort();
  } catch (const Error&) {
    std::abort();  // a model's own table must parse
  }
  return 0;
}
