#pragma once
// The JSON Schema of the scenario format (docs/scenario.schema.json) and the key-by-key table of
// docs/scenario.md, both written from the key patterns (schema_keys.h), which come from the
// table of card fields: `hsri3d schema` prints them, and a test checks that the files in docs/
// are what it prints.

#include <nlohmann/json.hpp>
#include <string>

namespace hsri3d {

nlohmann::ordered_json scenario_schema();

// Markdown table: key, meaning, unit on the card and the units accepted, card and field.
std::string scenario_keys_markdown();

}  // namespace hsri3d
