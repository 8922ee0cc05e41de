#include "run_support/command_line.hpp"

#include <iostream>

#include "shared_materials/parameters.hpp"

namespace ringfrag {

bool CommandLine::parse(int argc, char** argv, const std::string& usage,
                        std::string& case_file) const {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      std::cout << usage;
      return false;
    }
    if (const auto o = options_.find(arg); o != options_.end()) {
      if (i + 1 >= argc) throw InputError("option " + arg + " needs a value");
      o->second(argv[++i]);
    } else if (const auto f = flags_.find(arg); f != flags_.end()) {
      f->second();
    } else if (!arg.empty() && arg[0] != '-' && case_file.empty()) {
      case_file = arg;
    } else {
      throw InputError("unknown option '" + arg + "' (see --help)");
    }
  }
  if (case_file.empty()) throw InputError("no case file given (see --help)");
  return true;
}

double positive_number(const std::string& option, const std::string& text) {
  double v = 0;
  if (!parse_finite_number(text, v) || !(v > 0)) {
    throw InputError(option + " expects a positive number, got '" + text + "'");
  }
  return v;
}

void case_entry_option(CommandLine& line, const std::string& option, const std::string& entry,
                       std::vector<std::string>& sets) {
  line.option(option, [option, entry, &sets](const std::string& value) {
    positive_number(option, value);
    sets.push_back(entry + "=" + value);
  });
}

}  // namespace ringfrag
