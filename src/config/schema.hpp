#pragma once
// Internal to the config module: key tables. One row (Field) per value of a section says its key,
// the units it may be given in, its allowed range, where it is stored and what it means with its
// provenance; its default is the struct's own. The strict reader, the resolved writer, the Monte
// Carlo study's field list and docs/scenario-reference.md are all made from these rows
// (scenario_schema.hpp holds the scenario's tables), so a key is spelled once.
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "load_detail.hpp"
#include "units.hpp"
#include "inpipe/core/error.hpp"

namespace inpipe::config::detail {

// A member of T of type V, reachable from a T (to read into) and from a const T (to write out).
// Made from one generic lambda, INPIPE_MEMBER(path), converted into both function types.
template <typename T, typename V>
struct Member {
  V& (*ref)(T&) = nullptr;
  const V& (*get)(const T&) = nullptr;
  Member() = default;
  template <typename F>
  Member(F f) : ref(f), get(f) {}  // NOLINT: implicit from the lambda, by design
};
// (The return type is spelled decltype((o.path)), not auto&: clang cannot convert a generic lambda
// returning auto& to a function pointer.)
#define INPIPE_MEMBER(path) [](auto& o) -> decltype((o.path)) { return o.path; }

enum class FieldKind {
  number,   // a quantity: key + unit suffix (inclination_deg | inclination_rad), stored in SI
  integer,  // an int in [lo, hi]
  seed,     // an unsigned 64-bit integer
  choice,   // one of `names`; stored as the index (an enum's value, or true = 0 / false = 1)
};

template <typename T>
struct Field {
  FieldKind kind = FieldKind::number;
  std::string key;                  // number: the base the unit suffixes follow; otherwise the key
  const UnitKeys* units = nullptr;  // number: the spellings, in file order
  Range range;                      // number, in SI
  int lo = 0, hi = 0;               // integer
  std::vector<std::string> names;   // choice
  std::string meaning;              // one line: what it is, and where its default comes from
  Member<T, double> number;
  Member<T, int> integer;
  Member<T, std::uint64_t> seed;
  std::function<int(const T&)> get_choice;
  std::function<void(T&, int)> set_choice;
  std::function<const void*(const T&)> address;  // of the stored member, to find a row by its member

  // number: a word accepted instead of a number (flow.speed_mps: fitted), with its state:
  // set_word(t, true) when the word is given, set_word(t, false) when a number is.
  std::string word;
  std::function<bool(const T&)> is_word;
  std::function<void(T&, bool)> set_word;

  bool required = false;
  bool required_in_section = false;  // required only in a given section; its default stands otherwise
  std::string missing;               // integer, seed: what "missing KEY (...)" says
  std::string default_doc;           // the reference's default when the struct's says nothing (one of two keys)

  // Where the field applies (empty: always), judged on the values read before it. A key of a field
  // that does not apply is refused with refusal(t) when there is one; without one, its keys are not
  // allowed at all (the map's allowed keys leave it out, allowed_keys()).
  std::function<bool(const T&)> applies;
  std::function<std::string(const T&)> refusal;
  std::string applies_doc;                  // for the reference: "straight pipe only"
  std::function<bool(const T&)> written;    // when the resolved file writes it; empty: when it applies
  // Run after the field is read in a given map (given: its key was there).
  std::function<void(const Map&, const Field&, bool given, T&)> after;
  // Run when the key is not given, whether its section is or not.
  std::function<void(T&)> if_absent;

  // Every spelling, in file order, each after `prefix` (a study spells goal.speed_mps goal_speed_mps).
  std::vector<std::string> keys(const std::string& prefix = "") const {
    if (kind != FieldKind::number) return {prefix + key};
    std::vector<std::string> out;
    for (const UnitKey& u : *units) out.push_back(prefix + key + u.suffix);
    return out;
  }
  // The SI spelling: the key of resolved files (and of checks after loading).
  std::string si_key() const {
    if (kind != FieldKind::number) return key;
    for (const UnitKey& u : *units)
      if (u.unit.is_si()) return key + u.suffix;
    check(false, "every quantity has an SI spelling");
    return key;
  }
  bool is_written(const T& t) const { return written ? written(t) : (!applies || applies(t)); }

  // The value as the resolved file writes it.
  std::string text(const T& t) const {
    switch (kind) {
      case FieldKind::number:
        return !word.empty() && is_word(t) ? word : exact_number(number.get(t));
      case FieldKind::integer: return std::to_string(integer.get(t));
      case FieldKind::seed: return std::to_string(seed.get(t));
      case FieldKind::choice: return names.at(static_cast<std::size_t>(get_choice(t)));
    }
    return "";
  }

  // Modifiers, used where the tables are built.
  Field& require(const std::string& what = "") {
    required = true;
    missing = what;
    return *this;
  }
  // Required in a given section; an absent section leaves the default (pipe: the default pipe).
  Field& require_in_section() {
    required = true;
    required_in_section = true;
    return *this;
  }
  Field& only_if(std::function<bool(const T&)> pred, std::string doc,
                 std::function<std::string(const T&)> why = nullptr) {
    applies = std::move(pred);
    applies_doc = std::move(doc);
    refusal = std::move(why);
    return *this;
  }
  Field& written_if(std::function<bool(const T&)> pred) {
    written = std::move(pred);
    return *this;
  }
  Field& then(std::function<void(const Map&, const Field&, bool, T&)> hook) {
    after = std::move(hook);
    return *this;
  }
  Field& when_absent(std::function<void(T&)> hook) {
    if_absent = std::move(hook);
    return *this;
  }
  Field& or_word(std::string w, std::function<bool(const T&)> is, std::function<void(T&, bool)> set) {
    word = std::move(w);
    is_word = std::move(is);
    set_word = std::move(set);
    return *this;
  }
};

// Row makers. `at` is INPIPE_MEMBER(path) of the stored value.
template <typename T, typename F>
Field<T> number_field(std::string base, const UnitKeys& units, Range range, F at, std::string meaning) {
  Field<T> f;
  f.kind = FieldKind::number;
  f.key = std::move(base);
  f.units = &units;
  f.range = range;
  f.number = Member<T, double>(at);
  f.address = [m = f.number](const T& t) -> const void* { return &m.get(t); };
  f.meaning = std::move(meaning);
  return f;
}

// A quantity read by hand into a place of the reader's choosing (read_number_as), with no member of
// its own: a row for the allowed keys, the spellings and the reference.
template <typename T>
Field<T> quantity_row(std::string base, const UnitKeys& units, Range range, std::string meaning) {
  Field<T> f;
  f.kind = FieldKind::number;
  f.key = std::move(base);
  f.units = &units;
  f.range = range;
  f.address = [](const T&) -> const void* { return nullptr; };
  f.meaning = std::move(meaning);
  return f;
}

template <typename T, typename F>
Field<T> integer_field(std::string key, int lo, int hi, F at, std::string meaning) {
  Field<T> f;
  f.kind = FieldKind::integer;
  f.key = std::move(key);
  f.lo = lo;
  f.hi = hi;
  f.integer = Member<T, int>(at);
  f.address = [m = f.integer](const T& t) -> const void* { return &m.get(t); };
  f.meaning = std::move(meaning);
  return f;
}

template <typename T, typename F>
Field<T> seed_field(std::string key, F at, std::string meaning) {
  Field<T> f;
  f.kind = FieldKind::seed;
  f.key = std::move(key);
  f.seed = Member<T, std::uint64_t>(at);
  f.address = [m = f.seed](const T& t) -> const void* { return &m.get(t); };
  f.meaning = std::move(meaning);
  return f;
}

// An enum E whose values are 0 .. n-1, named by `to_text` (the module's own to_string).
template <typename T, typename E, typename F>
Field<T> enum_field(std::string key, int n, std::string (*to_text)(E), F at, std::string meaning) {
  Field<T> f;
  f.kind = FieldKind::choice;
  f.key = std::move(key);
  for (int i = 0; i < n; ++i) f.names.push_back(to_text(static_cast<E>(i)));
  const Member<T, E> m(at);
  f.get_choice = [m](const T& t) { return static_cast<int>(m.get(t)); };
  f.set_choice = [m](T& t, int i) { m.ref(t) = static_cast<E>(i); };
  f.address = [m](const T& t) -> const void* { return &m.get(t); };
  f.meaning = std::move(meaning);
  return f;
}

// A bool, written true | false.
template <typename T, typename F>
Field<T> flag_field(std::string key, F at, std::string meaning) {
  Field<T> f;
  f.kind = FieldKind::choice;
  f.key = std::move(key);
  f.names = {"true", "false"};
  const Member<T, bool> m(at);
  f.get_choice = [m](const T& t) { return m.get(t) ? 0 : 1; };
  f.set_choice = [m](T& t, int i) { m.ref(t) = i == 0; };
  f.address = [m](const T& t) -> const void* { return &m.get(t); };
  f.meaning = std::move(meaning);
  return f;
}

// The keys a map of these fields allows, in file order, for a map whose earlier values are `t`'s
// (fields that do not apply and have no refusal are left out).
template <typename T>
std::vector<std::string> allowed_keys(const std::vector<Field<T>>& fields, const T& t) {
  std::vector<std::string> out;
  for (const Field<T>& f : fields)
    if (!f.applies || f.refusal || f.applies(t))
      for (const std::string& k : f.keys()) out.push_back(k);
  return out;
}

// The row of `fields` that stores `at` (INPIPE_MEMBER(path)): found by the member's address in
// a default T, so that code names a row by the member it fills, never by its key.
template <typename T, typename F>
const Field<T>* find_field(const std::vector<Field<T>>& fields, F at) {
  static const T probe{};
  const void* target = &at(probe);
  for (const Field<T>& f : fields)
    if (f.address(probe) == target && target != nullptr) return &f;
  return nullptr;
}
template <typename T, typename F>
const Field<T>& field_of(const std::vector<Field<T>>& fields, F at) {
  const Field<T>* f = find_field(fields, at);
  check(f != nullptr, "field_of: the member has a row in its table");
  return *f;
}

// Reads one field from `m` into `t` (keys after `prefix`); returns whether its key was given.
template <typename T>
bool read_field(const Map& m, const Field<T>& f, T& t, const std::string& prefix = "") {
  const std::vector<std::string> keys = f.keys(prefix);
  if (f.applies && !f.applies(t)) {
    for (const std::string& k : keys)
      if (m.find(k) && f.refusal) m.at(k).fail(f.refusal(t));
    return false;
  }
  bool given = false;
  const std::string& key = keys.front();
  switch (f.kind) {
    case FieldKind::number: {
      if (!f.word.empty()) {
        if (const YAML::Node* n = m.find(key)) {
          const bool w = n->IsScalar() && n->Scalar() == f.word;
          f.set_word(t, w);
          if (w) {
            given = true;
            break;
          }
          if (!is_number(*n))
            m.at(key).fail("expected a number " + f.range.describe(f.units->front().unit) + " or \"" + f.word + "\"");
        }
      }
      given = !quantity(m, prefix + f.key, *f.units, f.range, f.number.ref(t), f.required).empty();
      break;
    }
    case FieldKind::integer:
      given = m.find(key) != nullptr;
      if (!given && f.required) m.where().fail("missing " + key + " (" + f.missing + ")");
      integer(m, key, f.lo, f.hi, f.integer.ref(t));
      break;
    case FieldKind::seed:
      given = m.find(key) != nullptr;
      if (!given && f.required) m.where().fail("missing " + key + " (" + f.missing + ")");
      if (given) f.seed.ref(t) = to_uint64(*m.find(key), m.at(key));
      break;
    case FieldKind::choice: {
      given = m.find(key) != nullptr;
      if (!given && !f.required) break;
      const std::string s = choice(m, key, f.names);
      for (std::size_t i = 0; i < f.names.size(); ++i)
        if (f.names[i] == s) f.set_choice(t, static_cast<int>(i));
      break;
    }
  }
  if (f.after) f.after(m, f, given, t);
  if (!given && f.if_absent) f.if_absent(t);
  return given;
}

// A number field read into `out` instead of its own member, under `prefix` (a study's roll_deg
// is read as the scenario's start roll is, into the study's own value).
template <typename T>
std::string read_number_as(const Map& m, const Field<T>& f, double& out, const std::string& prefix = "") {
  check(f.kind == FieldKind::number, "read_number_as: a number field");
  return quantity(m, prefix + f.key, *f.units, f.range, out, f.required);
}

template <typename T>
void read_fields(const Map& m, const std::vector<Field<T>>& fields, T& t) {
  for (const Field<T>& f : fields) read_field(m, f, t);
}

// A section that is not given: each field's when_absent.
template <typename T>
void absent_fields(const std::vector<Field<T>>& fields, T& t) {
  for (const Field<T>& f : fields)
    if (f.if_absent) f.if_absent(t);
}

// "  key: value" lines, at `indent`, of the fields the resolved file writes.
template <typename T>
void write_block(std::ostream& o, const std::vector<Field<T>>& fields, const T& t, const std::string& indent) {
  for (const Field<T>& f : fields)
    if (f.is_written(t)) o << indent << f.si_key() << ": " << f.text(t) << "\n";
}

// "key: value, key: value" of fields [begin, end) that the resolved file writes.
template <typename T>
std::string flow_entries(const std::vector<Field<T>>& fields, const T& t, std::size_t begin = 0,
                         std::size_t end = static_cast<std::size_t>(-1)) {
  std::string out;
  for (std::size_t i = begin; i < fields.size() && i < end; ++i)
    if (fields[i].is_written(t)) out += (out.empty() ? "" : ", ") + fields[i].si_key() + ": " + fields[i].text(t);
  return out;
}

}  // namespace inpipe::config::detail
