// Mission files and output writers (include/mslv/io/). The writers are the C++ ones, so files
// written from Python are byte-identical to mslv-run's.
#include <optional>
#include <sstream>

#include "bindings.hpp"
#include "mslv/io/mission_loader.hpp"
#include "mslv/io/output_writers.hpp"

namespace mslv_py {

void bind_io(py::module_& m) {
  m.def(
      "load_mission",
      [](const std::string& path, bool confine_tables) {
        mslv::LoadOptions options;
        options.confine_tables = confine_tables;
        return mslv::load_mission(path, options);
      },
      py::arg("path"), py::kw_only(), py::arg("confine_tables") = false,
      "Loads and validates a mission file (TOML). Relative table paths resolve against the file's\n"
      "folder; with confine_tables they must lie inside it. Raises ConfigError (file, line, key)\n"
      "naming the bad value and what is allowed.");
  m.def(
      "load_mission_string",
      [](const std::string& text, const std::string& base_dir, const std::string& name, bool confine_tables) {
        mslv::LoadOptions options;
        options.confine_tables = confine_tables;
        return mslv::load_mission_string(text, base_dir, name, options);
      },
      py::arg("text"), py::arg("base_dir") = ".", py::arg("name") = "<string>", py::kw_only(),
      py::arg("confine_tables") = true,
      "Same as load_mission, from TOML text; base_dir resolves relative table paths (and confines\n"
      "them, unless confine_tables=False), name labels messages.");
  m.def("validate", [](const mslv::Mission& mission) { mslv::validate(mission); }, py::arg("mission"),
        "Checks a mission as the loader does. Raises ConfigError with the mission-file key path.");

  m.def("write_trajectory_csv",
        [](const std::string& path, const PySimulation& s) { mslv::write_trajectory_csv(path, s.sim->trajectory()); },
        py::arg("path"), py::arg("simulation"), "Writes the trajectory CSV atomically (as mslv-run -o).");
  m.def("write_events_csv",
        [](const std::string& path, const PySimulation& s) { mslv::write_events_csv(path, s.sim->event_table()); },
        py::arg("path"), py::arg("simulation"), "Writes the event table CSV atomically (as mslv-run --events).");
  m.def("write_summary_json",
        [](const std::string& path, const PySimulation& s) {
          mslv::write_summary_json(path, s.sim->summary(), s.sim->mission());
        },
        py::arg("path"), py::arg("simulation"), "Writes the summary JSON atomically (as mslv-run --summary).");
  m.def(
      "write_outputs",
      [](const PySimulation& s, const std::optional<std::string>& trajectory, const std::optional<std::string>& events,
         const std::optional<std::string>& summary, const std::vector<std::string>& inputs) {
        std::vector<mslv::OutputFile> outputs;
        const mslv::Simulation& sim = *s.sim;
        if (trajectory)
          outputs.push_back({"trajectory", *trajectory, [&](std::ostream& o) { mslv::write_trajectory_csv(o, sim.trajectory()); }});
        if (events) outputs.push_back({"events", *events, [&](std::ostream& o) { mslv::write_events_csv(o, sim.event_table()); }});
        if (summary)
          outputs.push_back(
              {"summary", *summary, [&](std::ostream& o) { mslv::write_summary_json(o, sim.summary(), sim.mission()); }});
        py::gil_scoped_release release;
        mslv::write_outputs(outputs, inputs);
      },
      py::arg("simulation"), py::kw_only(), py::arg("trajectory") = py::none(), py::arg("events") = py::none(),
      py::arg("summary") = py::none(), py::arg("inputs") = std::vector<std::string>{},
      "Writes the given outputs all or nothing (mslv-run's -o, --events, --summary): refuses two outputs\n"
      "naming one file or an output naming one of `inputs` before writing; renames the files into place\n"
      "only when every one is complete.");
  m.def("trajectory_csv",
        [](const PySimulation& s) {
          std::ostringstream os;
          mslv::write_trajectory_csv(os, s.sim->trajectory());
          return os.str();
        },
        py::arg("simulation"), "The trajectory CSV as text.");
  m.def("events_csv",
        [](const PySimulation& s) {
          std::ostringstream os;
          mslv::write_events_csv(os, s.sim->event_table());
          return os.str();
        },
        py::arg("simulation"), "The event table CSV as text.");
}

}  // namespace mslv_py
