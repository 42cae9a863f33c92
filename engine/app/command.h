// The `shaker` command line: every subcommand is a Command in the table of commands.cc, with
// its own file under app/. Commands write to the streams they are given and return the exit
// status; errors from the engine arrive as shaker::Error and are printed by main.
#pragma once

#include <iosfwd>
#include <span>
#include <string>

namespace shaker::app {

struct Command {
  const char* name;
  const char* summary;  // one line for `shaker --help`
  const char* usage;    // the full text for `shaker NAME --help`
  int (*run)(std::span<const std::string> args, std::ostream& out, std::ostream& err);
};

std::span<const Command> commands();

// True when args holds --help or -h.
bool wants_help(std::span<const std::string> args);

}  // namespace shaker::app
