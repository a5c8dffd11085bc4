// The Python module hsri3d: the engine driven from Python (docs/python.md).
#include "bindings.h"

PYBIND11_MODULE(hsri3d, m) {
  using namespace hsri3d::python;
  m.doc() =
      "hsri3d: the HSRI three-dimensional crash victim simulator (1971) from Python.\n\n"
      "read()/loads() a card deck or scenario, change values by the scenario's names, run() it,\n"
      "and get the channels as NumPy arrays, the printed pages, the injury data and the files\n"
      "`hsri3d run` writes. simulate()/continue_run() stop and continue a run; study() runs a\n"
      "study into the database of `hsri3d study`. Errors are\n"
      "hsri3d.Error. Units are the report's: inches, pounds, seconds, degrees (g for linear\n"
      "accelerations), as on the printed pages; every channel names its unit.";
  m.attr("__version__") = HSRI3D_VERSION;
  bind_errors(m);
  bind_input(m);
  bind_scenario_values(m);
  bind_result(m);
  bind_run(m);
  bind_study(m);
}
