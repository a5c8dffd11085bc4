#pragma once
// A small ordered tree of maps, lists and scalars that the scenario writer fills by key path
// ("contacts.back_seat.corners[0].middle[1]") and prints as YAML in the layout a person reads:
// maps in block style, lists of scalars in flow style ([19.4 in, 0 in, 18 in]).

#include <string>
#include <utility>
#include <vector>

namespace hsri3d::scenario {

struct Tree {
  enum class Kind { None, Map, List, Scalar };
  Kind kind = Kind::None;
  std::vector<std::pair<std::string, Tree>> map;
  std::vector<Tree> list;
  std::string scalar;
  bool quoted = false;  // a text scalar: always written in double quotes
  std::string comment;  // written after the key (block maps) as "# ..."

  Tree& child(const std::string& key);  // creates the entry (and makes this a map)
  const Tree* find(const std::string& key) const;
  Tree& item(std::size_t i);  // creates items up to i (and makes this a list)
  bool empty() const { return kind == Kind::None; }

  // Defined in tree.cpp, where Tree is complete: the map's entries hold a Tree, and clang with
  // libstdc++ refuses to instantiate their destructor inside the class.
  Tree();
  ~Tree();
  Tree(const Tree&);
  Tree(Tree&&) noexcept;
  Tree& operator=(const Tree&);
  Tree& operator=(Tree&&) noexcept;
};

// Sets the scalar at `path` (keys separated by '.', list items as [n]), creating what is missing.
void set_path(Tree& root, const std::string& path, const std::string& value, bool quoted = false);
const Tree* find_path(const Tree& root, const std::string& path);

// YAML text of the tree (a map at the top).
std::string emit_yaml(const Tree& root);

// "contacts.{}.corners[#]" with {} and # replaced.
std::string substitute(const std::string& pattern, const std::string& name, int index);

}  // namespace hsri3d::scenario
