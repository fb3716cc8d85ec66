// collbing-org: validate goal and role models and print goal trees.
//
//   collbing-org validate FILE...          counts per file; exit 2 with file:line errors
//   collbing-org tree FILE [--dot]         specification tree (goal model) or roles
//   collbing-org tree FILE --instances [--dot]   the instance tree right after initialization
#include <iostream>
#include <string>
#include <vector>

#include "collbing/organization/goal_tree.h"
#include "collbing/organization/model_io.h"
#include "collbing/organization/render.h"

namespace {

int usage() {
  std::cerr << "usage: collbing-org validate FILE...\n"
               "       collbing-org tree FILE [--dot] [--instances]\n";
  return 1;
}

int validate(const std::vector<std::string>& args) {
  if (args.empty()) {
    return usage();
  }
  std::vector<std::filesystem::path> files(args.begin(), args.end());
  collbing::core::Diagnostics diags;
  for (const auto& s : collbing::org::validateModelFiles(files, diags)) {
    std::cout << s.str() << "\n";
  }
  if (!diags.ok()) {
    std::cerr << diags.str();
    return 2;
  }
  return 0;
}

int tree(const std::vector<std::string>& args) {
  std::string file;
  bool dot = false;
  bool instances = false;
  for (const auto& a : args) {
    if (a == "--dot") {
      dot = true;
    } else if (a == "--instances") {
      instances = true;
    } else if (file.empty() && !a.starts_with("--")) {
      file = a;
    } else {
      return usage();
    }
  }
  if (file.empty()) {
    return usage();
  }
  collbing::core::Diagnostics diags;
  const auto text = collbing::org::readTextFile(file, diags);
  if (text && collbing::org::isRoleFormat(collbing::org::detectFormat(*text))) {
    auto roles = collbing::org::parseRoleModel(*text, file, diags);
    if (roles && !dot && !instances) {
      std::cout << collbing::org::roleModelText(*roles);
      return 0;
    }
    if (roles) {
      std::cerr << file << ": --dot and --instances apply to goal models only\n";
      return 1;
    }
  } else if (text) {
    auto goals = collbing::org::parseGoalModel(*text, file, diags);
    if (goals && instances) {
      collbing::org::GoalTree t(*goals);
      t.initialize();
      std::cout << (dot ? collbing::org::instanceTreeDot(t) : collbing::org::instanceTreeText(t));
      return 0;
    }
    if (goals) {
      std::cout << (dot ? collbing::org::specTreeDot(*goals) : collbing::org::specTreeText(*goals));
      return 0;
    }
  }
  std::cerr << diags.str();
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    return usage();
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "validate") {
    return validate(args);
  }
  if (command == "tree") {
    return tree(args);
  }
  return usage();
}
