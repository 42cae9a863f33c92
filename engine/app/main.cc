#include <iostream>
#include <string>
#include <vector>

#include "app/command.h"
#include "core/error.h"

#ifndef SHAKER_VERSION
#define SHAKER_VERSION "0.0.0"
#endif

namespace {

void print_help(std::ostream& out) {
  out << "shaker — scripted humanoid motion synthesis (Grassia 2000's motion models)\n\n"
         "usage: shaker COMMAND [ARGS...]\n       shaker COMMAND --help\n\ncommands:\n";
  for (const auto& c : shaker::app::commands()) {
    std::string name = c.name;
    name.resize(14, ' ');
    out << "  " << name << c.summary << "\n";
  }
  out << "\noptions:\n  --help        this text\n  --version     print the version\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    print_help(std::cerr);
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_help(std::cout);
    return 0;
  }
  if (args[0] == "--version") {
    std::cout << "shaker " << SHAKER_VERSION << "\n";
    return 0;
  }
  std::vector<std::string> names;
  for (const auto& c : shaker::app::commands()) {
    names.push_back(c.name);
    if (args[0] != c.name) continue;
    std::vector<std::string> rest(args.begin() + 1, args.end());
    if (shaker::app::wants_help(rest)) {
      std::cout << c.usage;
      return 0;
    }
    try {
      return c.run(rest, std::cout, std::cerr);
    } catch (const shaker::Error& e) {
      std::cerr << "shaker " << c.name << ": " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "shaker " << c.name << ": internal error: " << e.what() << "\n";
      return 70;
    }
  }
  std::cerr << "shaker: unknown command " << shaker::describe_token(args[0])
            << shaker::did_you_mean(args[0], names)
            << "\nrun 'shaker --help' for the list of commands\n";
  return 2;
}
