// Strict loading of scenario-set studies (config/scenario_set.hpp). An override's key is looked up
// in the scenario schema's own tables (scenario_schema.hpp), and applied by writing it into the
// case file's document in place of every spelling of that value, which the scenario loader then
// reads as it reads any scenario file: one reader, one set of checks.
#include <algorithm>
#include <filesystem>

#include "inpipe/config/load.hpp"
#include "inpipe/config/scenario_set.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "load_detail.hpp"
#include "scenario_schema.hpp"

namespace inpipe::config {
namespace {

using namespace detail;

const char* const kKind = "scenario_set";

bool is_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
}

// The table section and row an override key names, or InputError at `w` listing what is allowed.
std::pair<const ScenarioSection*, const Field<Scenario>*> override_field(const std::string& key, const Where& w) {
  const std::size_t dot = key.find('.');
  std::vector<std::string> sections;
  for (const ScenarioSection& s : scenario_sections())
    if (s.kind == SectionKind::fields) sections.push_back(s.key);
  if (dot == std::string::npos)
    w.fail("\"" + key + "\" is not a scenario key: give section.key, the section one of " + join(sections));
  const std::string section = key.substr(0, dot), name = key.substr(dot + 1);
  for (const ScenarioSection& s : scenario_sections()) {
    if (s.key != section) continue;
    if (s.kind != SectionKind::fields)
      w.fail("\"" + key + "\": section " + section + " cannot be overridden here; allowed sections: " + join(sections));
    for (const Field<Scenario>& f : s.fields) {
      const std::vector<std::string> keys = f.keys();
      if (std::find(keys.begin(), keys.end(), name) != keys.end()) return {&s, &f};
    }
    w.fail("\"" + key + "\" is not a scenario key; " + section + " has: " + join(section_keys(s)));
  }
  w.fail("\"" + key + "\" is not a scenario key: section " + section + " is not one of " + join(sections));
}

std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// A map of overrides {section.key: value, ...}, each key checked against the schema.
std::vector<ScenarioOverride> read_overrides(const YAML::Node& node, const Where& w) {
  if (!node.IsMap()) w.fail("expected a map of scenario keys, e.g. {sensors.localization: fused}");
  std::vector<ScenarioOverride> out;
  for (const auto& kv : node) {
    const std::string key = to_text(kv.first, w);
    const Where at = w.key(key);
    const Field<Scenario>* f = override_field(key, at).second;
    if (f == scenario_field(INPIPE_MEMBER(sim.seed)).field) at.fail("the study's seeds set sim.seed; do not override it");
    for (const ScenarioOverride& o : out)
      if (override_field(o.key, at).second == f) at.fail("\"" + key + "\" sets the value " + o.key + " already sets");
    if (!kv.second.IsScalar() && !kv.second.IsSequence() && !kv.second.IsNull())
      at.fail("expected a value (a scalar or a list), or null: the case file's value removed, the default applies");
    out.push_back({key, yaml_text(kv.second)});
  }
  return out;
}

// The case file's document with the overrides written in, each replacing every spelling of its value.
std::string with_overrides(const std::string& text, const std::string& file, const std::vector<ScenarioOverride>& overrides) {
  YAML::Node doc = parse_document(text, file);
  if (!doc.IsMap()) throw InputError(file, "", "expected a scenario map");
  for (const ScenarioOverride& o : overrides) {
    const auto [section, field] = override_field(o.key, Where{file, ""});
    YAML::Node sec = doc[section->key];
    if (!sec || sec.IsNull()) {
      doc[section->key] = YAML::Node(YAML::NodeType::Map);
      sec = doc[section->key];
    }
    if (!sec.IsMap()) throw InputError(file, section->key, "expected a map");
    for (const std::string& k : field->keys()) sec.remove(k);
    const YAML::Node value = YAML::Load(o.value);
    if (!value.IsNull()) sec[o.key.substr(o.key.find('.') + 1)] = value;
  }
  YAML::Emitter e;
  e << doc;
  return e.c_str();
}

// The cross product of the axes' variants, axes in file order, names joined by "+".
std::vector<ScenarioSetVariant> read_variants(const Map& root, const std::vector<ScenarioOverride>& common) {
  std::vector<ScenarioSetVariant> out{{"", common}};
  const YAML::Node* n = root.find("variants");
  if (!n) {
    out.front().name = "as_given";
    return out;
  }
  const Where w = root.at("variants");
  if (!n->IsMap() || n->size() == 0) w.fail("expected a map of axes, each a map of named variants of overrides");
  for (const auto& axis : *n) {
    const std::string axis_name = to_text(axis.first, w);
    const Where wa = w.key(axis_name);
    if (!is_name(axis_name)) wa.fail("an axis name is lower-case letters, digits and _");
    if (!axis.second.IsMap() || axis.second.size() == 0) wa.fail("expected a map of named variants, each a map of overrides");
    std::vector<ScenarioSetVariant> next;
    for (const ScenarioSetVariant& v : out) {
      std::vector<std::string> seen;
      for (const auto& var : axis.second) {
        const std::string name = to_text(var.first, wa);
        const Where wv = wa.key(name);
        if (!is_name(name)) wv.fail("a variant name is lower-case letters, digits and _");
        if (std::find(seen.begin(), seen.end(), name) != seen.end()) wv.fail("given twice");
        seen.push_back(name);
        ScenarioSetVariant c = v;
        c.name += (c.name.empty() ? "" : "+") + name;
        for (const ScenarioOverride& o : read_overrides(var.second, wv)) {
          for (const ScenarioOverride& p : c.overrides)
            if (override_field(p.key, wv).second == override_field(o.key, wv).second)
              wv.key(o.key).fail("sets the value that " + p.key + " sets already (in overrides or another axis)");
          c.overrides.push_back(o);
        }
        next.push_back(std::move(c));
      }
    }
    out = std::move(next);
  }
  return out;
}

std::vector<std::uint64_t> read_seeds(const Map& root) {
  const Where w = root.at("seeds");
  const Map m(root.need("seeds", "required: {first: N, last: M}, the sim.seed of each replicate"), w, {"first", "last"});
  const std::uint64_t first = to_uint64(m.need("first"), m.at("first"));
  const std::uint64_t last = to_uint64(m.need("last"), m.at("last"));
  if (last < first || last - first >= 10000) w.fail("needs first <= last and at most 10000 seeds");
  std::vector<std::uint64_t> s;
  for (std::uint64_t k = first; k <= last; ++k) s.push_back(k);
  return s;
}

ScenarioSetStudy parse(const std::string& text, const std::string& file, const std::string& base_dir) {
  const Map root(parse_document(text, file), Where{file, ""}, {"kind", "name", "scenarios", "seeds", "overrides", "variants"});
  if (to_text(root.need("kind"), root.at("kind")) != kKind) root.at("kind").fail(std::string("expected ") + kKind);
  ScenarioSetStudy st;
  st.source_file = file;
  st.name = to_text(root.need("name"), root.at("name"));
  if (!is_name(st.name)) root.at("name").fail("\"" + st.name + "\": use lower-case letters, digits and _ only");
  const YAML::Node& list = root.need("scenarios", "required: a list of scenario files relative to this file");
  const Where wl = root.at("scenarios");
  if (!list.IsSequence() || list.size() == 0) wl.fail("expected a non-empty list of scenario files");
  std::string hashed = "inpipe-scenario-set-v1\n" + text;
  for (std::size_t i = 0; i < list.size(); ++i) {
    ScenarioSetCase c;
    c.file = resolve(base_dir, to_text(list[i], wl.index(i)));
    c.name = std::filesystem::path(c.file).stem().string();
    for (const ScenarioSetCase& o : st.cases)
      if (o.name == c.name) wl.index(i).fail("case " + c.name + " is listed twice (cases are named by the file's stem)");
    c.text = read_file(c.file, "scenario file", " (" + wl.index(i).path + " of " + file + ")");
    hashed += "\n--- " + c.name + " ---\n" + c.text;
    st.cases.push_back(std::move(c));
  }
  st.seeds = read_seeds(root);
  std::vector<ScenarioOverride> common;
  if (const YAML::Node* n = root.find("overrides")) common = read_overrides(*n, root.at("overrides"));
  st.variants = read_variants(root, common);
  // Every (case, variant) scenario, loaded strictly now; a value an override makes invalid names
  // the study file and the override.
  for (const ScenarioSetCase& c : st.cases)
    for (const ScenarioSetVariant& v : st.variants) {
      const std::string dir = std::filesystem::path(c.file).parent_path().string();
      try {
        Scenario s = load_scenario_text(with_overrides(c.text, c.file, v.overrides), c.file, dir);
        s.source_file = c.file;
        st.built.push_back(std::move(s));
      } catch (const InputError& e) {
        if (v.overrides.empty()) throw;
        throw InputError(file, v.name == "as_given" ? "overrides" : "variants (" + v.name + ")",
                         "case " + c.name + " with these overrides: " + e.what());
      }
    }
  st.hash = fnv1a64_hex(hashed);
  return st;
}

}  // namespace

ScenarioSetTrial scenario_set_trial(const ScenarioSetStudy& study, std::size_t index) {
  check(index < study.trials(), "scenario_set_trial: index in range");
  const std::size_t k = index % study.seeds.size(), cv = index / study.seeds.size();
  return {cv / study.variants.size(), cv % study.variants.size(), k};
}

Scenario scenario_set_scenario(const ScenarioSetStudy& study, std::size_t index) {
  const ScenarioSetTrial t = scenario_set_trial(study, index);
  Scenario s = study.built.at(t.case_index * study.variants.size() + t.variant_index);
  s.sim.seed = study.seeds.at(t.seed_index);
  return s;
}

bool is_scenario_set_file(const std::string& path) {
  try {
    const YAML::Node doc = YAML::LoadFile(path);
    return doc.IsMap() && doc["kind"] && doc["kind"].IsScalar() && doc["kind"].Scalar() == kKind;
  } catch (...) {
    return false;
  }
}

ScenarioSetStudy load_scenario_set_file(const std::string& path) {
  return parse(read_file(path, "study file"), path, std::filesystem::path(path).parent_path().string());
}

ScenarioSetStudy load_scenario_set_text(const std::string& yaml, const std::string& display_name,
                                        const std::string& base_dir) {
  return parse(yaml, display_name, base_dir);
}

}  // namespace inpipe::config
