// Plain placeholders in `medea ... --help`: CLI11 shows an option's value as its type and its
// checks' names ("--seed UINT:UINT=1", "--cpus UINT:UINT in [1 - 1024]=1"), which says more
// about the parser than about the flag. This shows "--seed N (default: 1)", "--out TEXT",
// "--kind {box,...}", "(not with --resume)", "(with --from)" instead; an option's help text
// states its range. Included by main.cpp
// only (CLI11 is slow to compile).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace medea {

// "N" for integers, "X" for other numbers, the choices of an IsMember check, else "TEXT".
inline std::string PlainPlaceholder(const std::string& type_name) {
  const std::size_t set = type_name.find('{');
  if (set != std::string::npos) return type_name.substr(set, type_name.find('}', set) + 1 - set);
  const std::string base = type_name.substr(0, type_name.find(':'));
  if (base.find("INT") != std::string::npos) return "N";
  if (base.find("FLOAT") != std::string::npos || base.find("NUMBER") != std::string::npos) return "X";
  return base.empty() ? "" : "TEXT";
}

// Applies to every option of `app` and its subcommands that takes a value.
inline void UsePlainPlaceholders(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_size() == 0 || !option->get_option_text().empty()) continue;
    std::string text = PlainPlaceholder(option->get_type_name());
    if (!option->get_default_str().empty()) text += " (default: " + option->get_default_str() + ")";
    if (option->get_expected_max() == CLI::detail::expected_max_vector_size) text += " ...";
    if (option->get_required() && !option->get_positional()) text += " REQUIRED";
    for (const CLI::Option* other : option->get_excludes()) text += " (not with " + other->get_name() + ")";
    for (const CLI::Option* other : option->get_needs()) text += " (with " + other->get_name() + ")";
    option->option_text(text);
  }
  for (CLI::App* sub : app.get_subcommands(std::function<bool(CLI::App*)>{})) UsePlainPlaceholders(*sub);
}

}  // namespace medea
