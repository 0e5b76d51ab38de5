#include "cli/method_flags.hpp"

#include "solvers/method.hpp"

namespace teamtask::cli {
namespace {

/// One option name over every method that takes it.
struct Declared {
  methods::OptionInfo first;
  std::vector<std::string> methods;
  std::vector<std::string> helps;     ///< "method: help" per method
  std::vector<std::string> defaults;  ///< "value (method)" per method
  bool same_help = true;
  bool same_default = true;
};

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

}  // namespace

void add_method_flags(CLI::App& cmd, MethodFlags& flags) {
  std::vector<std::string> order;
  std::map<std::string, Declared> declared;
  for (const methods::MethodInfo& m : methods::list()) {
    for (const methods::OptionInfo& o : m.options) {
      auto [it, fresh] = declared.try_emplace(o.name, Declared{.first = o});
      Declared& d = it->second;
      if (fresh) order.push_back(o.name);
      d.same_help = d.same_help && o.help == d.first.help;
      d.same_default = d.same_default && o.default_text == d.first.default_text;
      d.methods.push_back(m.name);
      d.helps.push_back(m.name + ": " + o.help);
      d.defaults.push_back(o.default_text + " (" + m.name + ")");
    }
  }
  for (const std::string& name : order) {
    const Declared& d = declared.at(name);
    std::string help = d.same_help ? d.first.help + " [" + joined(d.methods, ", ") + "]"
                                   : joined(d.helps, "; ");
    if (!d.same_default && d.first.kind != "flag") help += " (default: " + joined(d.defaults, ", ") + ")";
    CLI::Option* option = nullptr;
    if (d.first.kind == "flag") {
      option = cmd.add_flag("--" + name, flags.flags[name], help);
    } else if (d.first.kind == "list") {
      // Repeated flags joined as methods::solve takes a list's items.
      option = cmd.add_option("--" + name, flags.text[name], help)
                   ->type_name("TEXT")
                   ->multi_option_policy(CLI::MultiOptionPolicy::Join)
                   ->delimiter(methods::kListSeparator);
    } else {
      option = cmd.add_option("--" + name, flags.text[name], help);
      option->type_name(d.first.kind == "integer" ? "INT" : d.first.kind == "number" ? "NUMBER" : "TEXT");
      if (d.same_default) option->default_str(d.first.default_text);
    }
    option->group("Method options (docs/methods.md)");
    flags.options[name] = option;
  }
}

std::map<std::string, std::string> given_options(const MethodFlags& flags) {
  std::map<std::string, std::string> out;
  for (const auto& [name, option] : flags.options) {
    if (option->count() == 0) continue;
    if (const auto f = flags.flags.find(name); f != flags.flags.end()) {
      out[name] = f->second ? "true" : "false";
    } else {
      out[name] = flags.text.at(name);
    }
  }
  return out;
}

std::vector<std::string> method_order() {
  std::vector<std::string> out;
  for (const methods::MethodInfo& m : methods::list()) out.push_back(m.name);
  return out;
}

}  // namespace teamtask::cli
