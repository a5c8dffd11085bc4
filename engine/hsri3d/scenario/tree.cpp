#include "hsri3d/scenario/tree.h"

#include <cstdlib>

namespace hsri3d::scenario {

Tree::Tree() = default;
Tree::~Tree() = default;
Tree::Tree(const Tree&) = default;
Tree::Tree(Tree&&) noexcept = default;
Tree& Tree::operator=(const Tree&) = default;
Tree& Tree::operator=(Tree&&) noexcept = default;

Tree& Tree::child(const std::string& key) {
  kind = Kind::Map;
  for (auto& [k, v] : map)
    if (k == key) return v;
  map.emplace_back(key, Tree{});
  return map.back().second;
}

const Tree* Tree::find(const std::string& key) const {
  for (const auto& [k, v] : map)
    if (k == key) return &v;
  return nullptr;
}

Tree& Tree::item(std::size_t i) {
  kind = Kind::List;
  if (list.size() <= i) list.resize(i + 1);
  return list[i];
}

namespace {

// Splits "a.b[2].c" into steps: keys, and indices as "[2]".
std::vector<std::string> steps(const std::string& path) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : path) {
    if (ch == '.') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else if (ch == '[') {
      if (!cur.empty()) out.push_back(cur);
      cur = "[";
    } else if (ch == ']') {
      out.push_back(cur + "]");
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool is_index(const std::string& s) { return !s.empty() && s[0] == '['; }
std::size_t index_of(const std::string& s) {
  return static_cast<std::size_t>(std::atoi(s.c_str() + 1));
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string scalar_text(const Tree& t) { return t.quoted ? quote(t.scalar) : t.scalar; }

bool all_scalars(const Tree& t) {
  for (const Tree& i : t.list)
    if (i.kind != Tree::Kind::Scalar) return false;
  return true;
}

std::string flow(const Tree& t) {
  if (t.kind == Tree::Kind::Scalar) return scalar_text(t);
  std::string s = "[";
  for (std::size_t i = 0; i < t.list.size(); ++i) s += (i ? ", " : "") + flow(t.list[i]);
  return s + "]";
}

// A list printed on one line: scalars, or lists of scalars.
bool flowable(const Tree& t) {
  if (t.kind != Tree::Kind::List) return false;
  // A list of points ("[0 s, 0 g]" items) reads best one point a line.
  for (const Tree& i : t.list)
    if (i.kind == Tree::Kind::Scalar && !i.quoted && !i.scalar.empty() && i.scalar[0] == '[')
      return false;
  for (const Tree& i : t.list)
    if (i.kind == Tree::Kind::Map || (i.kind == Tree::Kind::List && !all_scalars(i))) return false;
  return all_scalars(t) || t.list.size() <= 1;
}

void emit(const Tree& t, int indent, std::string& out);

void emit_value_after_key(const Tree& v, int indent, std::string& out, const std::string& comment) {
  const std::string note = comment.empty() ? "" : "  # " + comment;
  if (v.kind == Tree::Kind::Scalar || (v.kind == Tree::Kind::List && flowable(v))) {
    out += " " + flow(v) + note + "\n";
  } else if (v.kind == Tree::Kind::None) {
    out += " {}" + note + "\n";
  } else {
    out += note + "\n";
    emit(v, indent + 2, out);
  }
}

void emit(const Tree& t, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  if (t.kind == Tree::Kind::Map) {
    for (const auto& [k, v] : t.map) {
      out += pad + k + ":";
      emit_value_after_key(v, indent, out, v.comment);
    }
  } else if (t.kind == Tree::Kind::List) {
    for (const Tree& i : t.list) {
      if (i.kind == Tree::Kind::Map) {
        // "- key: value" with the other keys under the first
        bool first = true;
        for (const auto& [k, v] : i.map) {
          out += (first ? pad + "- " : pad + "  ") + k + ":";
          emit_value_after_key(v, indent + 2, out, v.comment);
          first = false;
        }
        if (i.map.empty()) out += pad + "- {}\n";
      } else {
        out += pad + "- " + flow(i) + "\n";
      }
    }
  }
}

}  // namespace

void set_path(Tree& root, const std::string& path, const std::string& value, bool quoted) {
  Tree* t = &root;
  for (const std::string& s : steps(path)) t = is_index(s) ? &t->item(index_of(s)) : &t->child(s);
  t->kind = Tree::Kind::Scalar;
  t->scalar = value;
  t->quoted = quoted;
}

const Tree* find_path(const Tree& root, const std::string& path) {
  const Tree* t = &root;
  for (const std::string& s : steps(path)) {
    if (is_index(s)) {
      if (t->kind != Tree::Kind::List || index_of(s) >= t->list.size()) return nullptr;
      t = &t->list[index_of(s)];
    } else {
      t = t->find(s);
      if (!t) return nullptr;
    }
  }
  return t;
}

std::string emit_yaml(const Tree& root) {
  std::string out;
  emit(root, 0, out);
  return out;
}

std::string substitute(const std::string& pattern, const std::string& name, int index) {
  std::string out;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern.compare(i, 2, "{}") == 0) {
      out += name;
      ++i;
    } else if (pattern[i] == '#') {
      out += std::to_string(index);
    } else {
      out += pattern[i];
    }
  }
  return out;
}

}  // namespace hsri3d::scenario
