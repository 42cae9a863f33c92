#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <span>
#include <sstream>
#include <string>

#include "core/error.h"
#include "core/text_file.h"
#include "io/mjcf.h"
#include "skeleton/character_table.h"
#include "skeleton/humanoid.h"

namespace shaker::app {

constexpr size_t kMaxCharacterTableBytes = size_t(1) << 20;

int run_export_mjcf(std::span<const std::string> args, std::ostream& out, std::ostream&) {
  std::string character, outfile;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--out") {
      if (i + 1 >= args.size()) throw Error("option --out needs a value");
      outfile = args[++i];
    } else if (!args[i].empty() && args[i][0] == '-') {
      throw Error("unknown option " + describe_token(args[i]) + did_you_mean(args[i], {"--out"}));
    } else if (character.empty()) {
      character = args[i];
    } else {
      throw Error("unexpected argument " + describe_token(args[i]));
    }
  }
  if (outfile.empty()) throw Error("usage: shaker export-mjcf [CHARACTER] --out FILE");
  std::unique_ptr<CharacterModel> table_model;
  const CharacterModel* model = &humanoid();
  if (!character.empty() && character != "humanoid") {
    if (!std::filesystem::exists(character))
      throw Error("unknown character " + describe_token(character) +
                  " (give 'humanoid' or a character table file in the humanoid.tsv layout)");
    const CharacterTable t = parse_character_table(
        read_text_file(character, "character table", kMaxCharacterTableBytes), character);
    std::string name = character.substr(character.find_last_of('/') + 1);
    name = name.substr(0, name.find('.'));
    table_model =
        std::make_unique<CharacterModel>(name, t.bodyparts, t.group_names, std::vector<Handle>{});
    model = table_model.get();
  }
  std::ofstream f(outfile, std::ios::binary);
  if (!f) throw Error("cannot write '" + outfile + "'");
  f << format_mjcf(*model);
  if (!f) throw Error("error writing '" + outfile + "'");
  out << "export-mjcf: " << model->class_name() << " (" << model->bodypart_count() << " bodies, "
      << model->dof_count() << " DOFs, " << model->total_mass() << " kg) -> " << outfile << "\n";
  return 0;
}

}  // namespace shaker::app
