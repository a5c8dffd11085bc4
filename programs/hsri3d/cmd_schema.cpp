// hsri3d schema [--markdown]: the JSON Schema of the scenario format (docs/scenario.schema.json),
// or the key-by-key table of docs/scenario.md, both written from the table of card fields.

#include <iostream>

#include "command.h"
#include "hsri3d/scenario/schema.h"

namespace hsri3d::cli {
namespace {

const RegisterCommand schema_command(
    "schema", "Print the JSON Schema of scenarios (or, --markdown, the table of their keys)",
    [](CLI::App* sub) {
      auto markdown = std::make_shared<bool>(false);
      sub->add_flag("--markdown", *markdown, "the key-by-key table of docs/scenario.md");
      sub->callback([markdown] {
        if (*markdown)
          std::cout << scenario_keys_markdown();
        else
          std::cout << scenario_schema().dump(2) << '\n';
      });
    });

}  // namespace
}  // namespace hsri3d::cli
