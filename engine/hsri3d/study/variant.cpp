// A run's Model from the study's base (variant.h).

#include "hsri3d/study/variant.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hsri3d/deck/deck.h"
#include "hsri3d/deck/number.h"
#include "hsri3d/scenario/naming.h"
#include "hsri3d/scenario/scenario.h"
#include "hsri3d/scenario/units.h"

namespace hsri3d::study {

namespace {

std::string read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The node at a key path ("belts.left_shoulder.anchor[1]"), or a message saying where the path
// leaves the base (with the keys that are there).
YAML::Node node_at(const YAML::Node& root, const std::string& path, std::string& problem) {
  YAML::Node cur = root;
  std::string done;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      continue;
    }
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      const std::string digits = path.substr(i + 1, close == std::string::npos ? 0 : close - i - 1);
      if (close == std::string::npos || digits.empty() ||
          digits.find_first_not_of("0123456789") != std::string::npos) {
        problem = "\"" + path + "\" is not a key path (list items are written [0], [1], ...)";
        return {};
      }
      const std::size_t k = std::stoul(digits);
      if (!cur.IsSequence() || k >= cur.size()) {
        problem = (done.empty() ? "the top" : done) + " is not a list with an item " + digits;
        return {};
      }
      cur.reset(cur[k]);
      done += "[" + digits + "]";
      i = close + 1;
      continue;
    }
    std::size_t end = path.find_first_of(".[", i);
    if (end == std::string::npos) end = path.size();
    const std::string key = path.substr(i, end - i);
    std::vector<std::string> keys;
    if (cur.IsMap())
      for (auto it = cur.begin(); it != cur.end(); ++it) keys.push_back(it->first.Scalar());
    const YAML::Node next = cur.IsMap() ? cur[key] : YAML::Node();
    if (!cur.IsMap() || !next) {
      const std::string near = scenario::did_you_mean(key, keys);
      problem = "the base has no \"" + key + "\" under " + (done.empty() ? "the top" : done) +
                (near.empty() ? "" : " (did you mean " + near + "?)");
      return {};
    }
    cur.reset(next);
    done += (done.empty() ? "" : ".") + key;
    i = end;
  }
  return cur;
}

// Field `field` of a record made from a scenario holding `columns`, as the reader makes it
// (Reader::make through make_card_record: the card's line with the field's columns, each field
// its columns and their number), the other fields and what the reader added kept.
void rewrite_field(CardRecord& r, std::size_t field, const std::string& columns) {
  CardField& f = r.fields[field];
  const auto begin = static_cast<std::size_t>(f.column_begin - 1);
  const auto width = static_cast<std::size_t>(f.column_end - f.column_begin + 1);
  r.text.replace(begin, width, width, ' ');
  r.text.replace(begin, std::min(width, columns.size()), columns, 0, width);
  f.raw = r.text.substr(begin, width);
  f.blank = f.raw.find_first_not_of(' ') == std::string::npos;
  const ParsedNumber n = parse_card_number(f.raw);
  f.value = n.value;
  f.problem = n.problem;
}

}  // namespace

StudyBase::StudyBase(Study& study) : name_(study.base_path) {
  if (!std::filesystem::is_regular_file(study.base_path))
    throw StudyError(study.base_where, "no such file: " + study.base_path);
  study.base_text = read_whole(study.base_path);
  std::vector<CardRecord> cards;  // the base's records, as the scenario reader makes them
  try {
    if (looks_like_scenario(study.base_text)) {
      text_ = study.base_text;
    } else {
      const DeckSet set = read_deck_text(study.base_text, study.base_path);
      text_ = scenario_from_cards(set.cards, ScenarioUnits::Report);
    }
    DeckSet set = read_scenario_text(text_, name_);
    if (set.decks.empty()) throw StudyError(study.base_where, study.base_path + ": no run");
    base_model_ = set.decks.front();
    base_model_.scenario = text_;
    cards = std::move(set.cards);
  } catch (const DeckError& e) {
    throw StudyError(study.base_where, "the base has errors:\n" + std::string(e.what()));
  }
  YAML::Node root;
  try {
    root = YAML::Load(text_);
  } catch (const YAML::Exception& e) {
    throw StudyError(study.base_where, std::string("the base is no YAML: ") + e.what());
  }
  for (std::size_t p = 0; p < study.parameters.size(); ++p) {
    Parameter& par = study.parameters[p];
    if (par.kind != Parameter::Kind::Path) continue;
    const Unit* first_unit = nullptr;
    for (std::size_t k = 0; k < par.paths.size(); ++k) {
      const std::string& path = par.paths[k];
      std::string problem;
      const YAML::Node n = node_at(root, path, problem);
      if (!problem.empty()) throw StudyError(par.where, "unknown path " + path + ": " + problem);
      if (!n.IsScalar())
        throw StudyError(par.where, "the base's " + path + " is a " + (n.IsMap() ? "map" : "list") +
                                        ", not a single value");
      std::string why;
      const auto v = parse_value_with_unit(n.Scalar(), why);
      if (!v)
        throw StudyError(par.where, "the base's " + path + " is \"" + n.Scalar() +
                                        "\", not a number a study can vary");
      const Unit* u = v->unit.empty() ? nullptr : find_unit(v->unit);
      if (k == 0) first_unit = u;
      if ((u == nullptr) != (first_unit == nullptr) ||
          (u && std::string(u->quantity) != first_unit->quantity))
        throw StudyError(par.where, "paths moved together hold the same quantity: " + path +
                                        " is \"" + n.Scalar() + "\", " + par.paths[0] + " is in " +
                                        (first_unit ? first_unit->symbol : "no unit"));
      const auto pos = static_cast<std::size_t>(n.Mark().pos);
      if (text_.compare(pos, n.Scalar().size(), n.Scalar()) != 0)
        throw StudyError(par.where, "the base's " + path +
                                        " must be written plainly (unquoted, on one line) for a "
                                        "study to vary it");
      spans_.push_back({pos, n.Scalar().size(), p, path});
    }
    if (par.unit.empty()) {
      if (first_unit) par.unit = first_unit->symbol;
    } else {
      const Unit* given = find_unit(par.unit);
      if (!given)
        throw StudyError(par.where,
                         "unknown unit \"" + par.unit + "\"" +
                             (first_unit ? std::string(" (") + first_unit->quantity + ": " +
                                               units_of_quantity(first_unit->quantity) + ")"
                                         : ""));
      if (!first_unit)
        throw StudyError(par.where,
                         "the base's " + par.paths[0] + " has no unit; give the parameter none");
      if (std::string(given->quantity) != first_unit->quantity)
        throw StudyError(par.where, "unit " + par.unit + " is no " + first_unit->quantity +
                                        " (the base's " + par.paths[0] + " is in " +
                                        first_unit->symbol + ")");
    }
  }
  std::sort(spans_.begin(), spans_.end(),
            [](const Span& a, const Span& b) { return a.begin < b.begin; });
  for (std::size_t i = 1; i < spans_.size(); ++i)
    if (spans_[i].begin == spans_[i - 1].begin)
      throw StudyError(study.parameters[spans_[i].parameter].where,
                       "two parameters vary the same path");
  parameters_ = study.parameters;
  find_targets(std::move(cards));
}

void StudyBase::find_targets(std::vector<CardRecord> cards) {
  // One run only: the runs after the first take its values as their own (a run says only what
  // it changes), which the records of the first do not show.
  const auto decks = std::count_if(cards.begin(), cards.end(), [](const CardRecord& c) {
    return c.kind == CardKind::Standard && c.letter == 'Z';
  });
  if (decks != 1) return;
  std::vector<std::vector<FieldTarget>> targets(spans_.size());
  for (std::size_t k = 0; k < spans_.size(); ++k) {
    // A plain number: not a name (a reference or a text), not a choice that has no unit, not
    // the field that selects its card's form.
    bool plain = true;
    auto look = [&](const CardRecord& r, std::size_t card, int special) {
      for (std::size_t f = 0; f < r.fields.size(); ++f) {
        if (r.fields[f].key != spans_[k].path) continue;
        const CardSpec* spec = card_spec(r);
        const FieldSpec* fs = spec ? spec->field(r.fields[f].number) : nullptr;
        plain = plain && fs && fs->range != FieldRange::Text && !*fs->refers_to &&
                !(*fs->choices && !*fs->unit) && !(fs->number == 1 && *spec->variant);
        targets[k].push_back({card, special, f, fs, 0});
      }
    };
    for (std::size_t i = 0; i < cards.size(); ++i) {
      look(cards[i], i, -1);
      for (std::size_t j = 0; j < cards[i].special.size(); ++j)
        look(cards[i].special[j], i, static_cast<int>(j));
    }
    // None: a name's number (ellipsoids.head.number), say.
    if (targets[k].empty() || !plain) return;
  }
  std::vector<std::size_t> rewritten;
  for (const auto& list : targets)
    for (const FieldTarget& t : list) rewritten.push_back(t.card);
  std::sort(rewritten.begin(), rewritten.end());
  rewritten.erase(std::unique(rewritten.begin(), rewritten.end()), rewritten.end());
  for (auto& list : targets)
    for (FieldTarget& t : list)
      t.copy = static_cast<std::size_t>(
          std::lower_bound(rewritten.begin(), rewritten.end(), t.card) - rewritten.begin());
  targets_ = std::move(targets);
  target_cards_ = std::move(rewritten);
  base_cards_ = std::move(cards);
}

std::string StudyBase::value_text(std::size_t parameter, double value) const {
  const Parameter& p = parameters_[parameter];
  // The shortest text that reads back as the same double.
  std::string text = fmt::format("{}", value);
  if (!p.unit.empty()) text += " " + p.unit;
  return text;
}

std::string StudyBase::scenario_for(const std::vector<double>& values) const {
  std::string out;
  out.reserve(text_.size() + 16 * spans_.size());
  std::size_t at = 0;
  for (const Span& s : spans_) {
    out.append(text_, at, s.begin - at);
    out += value_text(s.parameter, values[s.parameter]);
    at = s.begin + s.size;
  }
  out.append(text_, at, std::string::npos);
  return out;
}

void StudyBase::pulse_scales(const std::vector<double>& values, double& amplitude,
                             double& time) const {
  amplitude = 1.0;
  time = 1.0;
  for (std::size_t p = 0; p < parameters_.size(); ++p) {
    const Parameter& par = parameters_[p];
    if (par.kind == Parameter::Kind::Path) continue;
    if (!(values[p] > 0.0))
      throw StudyError(par.where,
                       fmt::format("{} = {}: a pulse scale must be positive", par.name, values[p]));
    (par.kind == Parameter::Kind::PulseAmplitude ? amplitude : time) *= values[p];
  }
}

void StudyBase::refuse(const std::vector<double>& values, const DeckError& e) const {
  // Name the parameter whose path the reader complains of, with the value it was given.
  std::string message;
  StudyPlace where = parameters_.empty() ? StudyPlace{} : parameters_[0].where;
  for (const DeckDiagnostic& d : e.diagnostics()) {
    if (!d.is_error()) continue;
    for (const Parameter& par : parameters_)
      for (const std::string& path : par.paths)
        if (d.key == path) where = par.where;
    message += (message.empty() ? "" : "; ") + (d.key.empty() ? "" : d.key + ": ") + d.message;
  }
  std::string given;
  for (std::size_t p = 0; p < values.size(); ++p)
    given += fmt::format("{}{} = {}{}", p ? ", " : "", parameters_[p].name, values[p],
                         parameters_[p].unit.empty() ? "" : " " + parameters_[p].unit);
  throw StudyError(where, "the values " + given + " are not acceptable: " + message);
}

Model StudyBase::model_for(const std::vector<double>& values) const {
  const std::string text = scenario_for(values);
  double amplitude = 1.0, time = 1.0;
  pulse_scales(values, amplitude, time);
  Model m;
  try {
    DeckSet set = read_scenario_text(text, name_);
    m = std::move(set.decks.front());
  } catch (const DeckError& e) {
    refuse(values, e);
  }
  scale_pulses(m, amplitude, time);
  m.scenario = text;
  return m;
}

// What a thread keeps of the base for its runs.
struct StudyBase::Workspace::Parsed {
  // The records' way: copies of the records the values rewrite, and the records of the deck
  // as the compiler reads them (the base's, these copies in place of theirs).
  std::vector<CardRecord> records;
  std::vector<const CardRecord*> deck;
  // The reader's way: the parsed base, made at the first run that goes that way, and the node
  // of each span in it.
  bool parsed = false;
  YAML::Node root;
  std::vector<YAML::Node> values;
  std::size_t from_cards = 0, by_the_reader = 0;
};

StudyBase::Workspace::Workspace() = default;
StudyBase::Workspace::~Workspace() = default;
StudyBase::Workspace::Workspace(Workspace&&) noexcept = default;
StudyBase::Workspace& StudyBase::Workspace::operator=(Workspace&&) noexcept = default;
std::size_t StudyBase::Workspace::from_cards() const { return parsed_ ? parsed_->from_cards : 0; }
std::size_t StudyBase::Workspace::by_the_reader() const {
  return parsed_ ? parsed_->by_the_reader : 0;
}

StudyBase::Workspace StudyBase::workspace() const {
  Workspace w;
  w.parsed_ = std::make_unique<Workspace::Parsed>();
  Workspace::Parsed& p = *w.parsed_;
  for (const std::size_t i : target_cards_) p.records.push_back(base_cards_[i]);
  for (const CardRecord& c : base_cards_) p.deck.push_back(&c);
  for (std::size_t j = 0; j < target_cards_.size(); ++j) p.deck[target_cards_[j]] = &p.records[j];
  return w;
}

std::optional<Model> StudyBase::model_from_cards(const std::vector<double>& values,
                                                 Workspace& workspace) const {
  Workspace::Parsed& p = *workspace.parsed_;
  // Every run writes every target, so that a copy keeps no value of the run before.
  for (std::size_t k = 0; k < spans_.size(); ++k) {
    const std::string text = value_text(spans_[k].parameter, values[spans_[k].parameter]);
    for (const FieldTarget& t : targets_[k]) {
      CardRecord& top = p.records[t.copy];
      CardRecord& r = t.special < 0 ? top : top.special[static_cast<std::size_t>(t.special)];
      std::string problem;
      const auto columns = card_field_columns(r.kind, *t.spec, text, problem);
      if (!columns) return std::nullopt;
      rewrite_field(r, t.field, *columns);
    }
  }
  DiagnosticList diagnostics;
  std::optional<Model> m = compile_deck_records(p.deck, name_, diagnostics);
  if (!m || diagnostics.error_count() > 0) return std::nullopt;
  ++p.from_cards;
  return m;
}

Model StudyBase::model_from_nodes(const std::vector<double>& values, Workspace& workspace) const {
  Workspace::Parsed& p = *workspace.parsed_;
  ++p.by_the_reader;
  if (!p.parsed) {
    p.root = YAML::Load(text_);  // parsed without error by the constructor
    for (const Span& s : spans_) {
      std::string problem;
      p.values.push_back(node_at(p.root, s.path, problem));
    }
    p.parsed = true;
  }
  // Each value as the text scenario_for writes in its place; the node keeps its place in the
  // base (line and column), as the run's text would have it.
  for (std::size_t k = 0; k < spans_.size(); ++k)
    p.values[k] = value_text(spans_[k].parameter, values[spans_[k].parameter]);
  Model m;
  try {
    DeckSet set = read_scenario_node(p.root, name_);
    m = std::move(set.decks.front());
  } catch (const DeckError& e) {
    refuse(values, e);
  }
  return m;
}

Model StudyBase::model_for(const std::vector<double>& values, Workspace& workspace) const {
  if (!workspace.ready()) workspace = this->workspace();
  double amplitude = 1.0, time = 1.0;
  pulse_scales(values, amplitude, time);
  std::optional<Model> from_cards;
  if (!base_cards_.empty()) from_cards = model_from_cards(values, workspace);
  Model m = from_cards ? std::move(*from_cards) : model_from_nodes(values, workspace);
  scale_pulses(m, amplitude, time);
  m.scenario = scenario_for(values);
  return m;
}

void scale_pulses(Model& model, double amplitude, double time) {
  if (amplitude == 1.0 && time == 1.0) return;
  for (AccelerationTable& t : model.acceleration_tables)
    for (auto& [at, value] : t.points) {
      at *= time;
      value *= amplitude;
    }
}

}  // namespace hsri3d::study
