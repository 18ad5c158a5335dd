// granclock._core: the Python binding (pybind11) of the library the CLI uses. Configurations load
// through the key table (the CLI's messages, as granclock.ConfigError), the MD runs through md::Run
// with the CLI's file observers when given a directory, and the flux model through run_flux_model.
// The GIL is released while the engine runs; sample callbacks and the Ctrl-C check take it back.
// The friendly Python API (dicts, numpy arrays, docstrings) is granclock/__init__.py.
#include <Python.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/ConfigKeys.hpp"
#include "flux/FluxLaws.hpp"
#include "flux/FluxRun.hpp"
#include "io/ConfigFile.hpp"
#include "io/CountsCsv.hpp"
#include "io/MdOutputs.hpp"
#include "io/MdRunFiles.hpp"
#include "io/OutputLayout.hpp"
#include "io/RunOutput.hpp"
#include "md/Run.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace granclock::python {
namespace {

Config load(const std::optional<std::string>& file, const std::vector<std::string>& overrides,
            const std::optional<std::string>& text) {
  ConfigSource src;
  if (file) src.file = *file;
  src.text = text;
  src.overrides = overrides;
  return load_config(src);
}

// counts as numpy arrays: t (n,), Nl, Nh, T (n, K).
py::dict counts_arrays(const CountSeries& c) {
  const auto n = static_cast<py::ssize_t>(c.size());
  const auto K = static_cast<py::ssize_t>(c.K);
  py::array_t<double> t(n), nl({n, K}), nh({n, K}), temp({n, K});
  auto tv = t.mutable_unchecked<1>();
  auto lv = nl.mutable_unchecked<2>(), hv = nh.mutable_unchecked<2>(), Tv = temp.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto si = static_cast<std::size_t>(i);
    tv(i) = c.t[si];
    for (py::ssize_t k = 0; k < K; ++k) {
      const auto sk = static_cast<std::size_t>(k);
      lv(i, k) = c.Nl[si][sk];
      hv(i, k) = c.Nh[si][sk];
      Tv(i, k) = c.T[si][sk];
    }
  }
  py::dict d;
  d["t"] = t;
  d["Nl"] = nl;
  d["Nh"] = nh;
  d["T"] = temp;
  return d;
}

// One column of a table of rows as a numpy array of T: rows[i].*field, in the rows' order.
template <class T, class Row, class Field>
py::array_t<T> column(const std::vector<Row>& rows, Field Row::*field) {
  py::array_t<T> a(static_cast<py::ssize_t>(rows.size()));
  auto out = a.template mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < out.shape(0); ++i) out(i) = static_cast<T>(rows[static_cast<std::size_t>(i)].*field);
  return a;
}

// crossings.csv's columns as arrays (compartments 1-based, species 0 light / 1 heavy).
py::dict crossings_arrays(const std::vector<CrossingRecord>& rows) {
  py::dict d;
  d["t"] = column<double>(rows, &CrossingRecord::t);
  d["id"] = column<std::uint32_t>(rows, &CrossingRecord::id);
  d["species"] = column<std::int32_t>(rows, &CrossingRecord::species);
  d["from"] = column<std::int32_t>(rows, &CrossingRecord::from);
  d["to"] = column<std::int32_t>(rows, &CrossingRecord::to);
  d["y"] = column<double>(rows, &CrossingRecord::y);
  d["z"] = column<double>(rows, &CrossingRecord::z);
  return d;
}

// profiles.csv's rows as arrays, in its order (io::profile_rows).
py::dict profile_arrays(const md::ProfileAccumulator& p, double area) {
  const auto rows = profile_rows(p, area);
  py::dict d;
  d["compartment"] = column<int>(rows, &ProfileRow::compartment);
  d["species"] = column<int>(rows, &ProfileRow::species);
  d["z_lo"] = column<double>(rows, &ProfileRow::z_lo);
  d["z_hi"] = column<double>(rows, &ProfileRow::z_hi);
  d["n"] = column<double>(rows, &ProfileRow::n);
  d["T"] = column<double>(rows, &ProfileRow::T);
  d["count"] = column<double>(rows, &ProfileRow::count);
  return d;
}

// What the Python side of an MD run sees: every crossing kept, and each sample passed to a
// callback, which may ask the run to stop by returning False.
class PythonObserver final : public md::RunObserver {
 public:
  std::vector<CrossingRecord> crossings;
  using SampleCallback = std::function<py::object(std::int64_t, double, const std::vector<double>&,
                                                  const std::vector<double>&, const std::vector<double>&)>;
  SampleCallback on_sample_cb;
  bool stop_asked = false;

  void on_crossing(const md::Run& run, const md::Crossing& c) override {
    crossings.push_back(
        CrossingRecord{c.t, run.simulation().original_index(c.i), c.species, c.from + 1, c.to + 1, c.y, c.z});
  }
  void on_sample(const md::Run& run, std::int64_t k) override {
    if (!on_sample_cb) return;
    const py::gil_scoped_acquire gil;
    const auto& c = run.record().counts;
    const py::object r = on_sample_cb(k, c.t.back(), c.Nl.back(), c.Nh.back(), c.T.back());
    if (!r.is_none() && !r.cast<bool>()) stop_asked = true;
  }
};

// An MD run driven from Python: md::Run, the run directory's files when `out` is given (the same
// files as `granclock md --out`), and the Python observer.
class PyMdRun {
 public:
  PyMdRun(const Config& cfg, const std::optional<std::string>& out) : run_(std::make_unique<md::Run>(cfg)) {
    if (out) {
      files_ = std::make_unique<MdRunFiles>(fs::path(*out), cfg, nullptr);
      files_->attach(*run_);
    }
    run_->add_observer(observer_);
  }

  // "finished" or "stopped"; raises KeyboardInterrupt after a Ctrl-C has stopped the run.
  std::string run(PythonObserver::SampleCallback on_sample) {
    observer_.on_sample_cb = std::move(on_sample);
    observer_.stop_asked = stop_requested_ = interrupted_ = false;
    run_->set_stop_request([this] {
      const py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) interrupted_ = true;  // the exception stays set, raised below
      return interrupted_ || stop_requested_ || observer_.stop_asked;
    });
    md::RunEnd end{};
    {
      const py::gil_scoped_release release;
      end = run_->run();
    }
    observer_.on_sample_cb = nullptr;
    if (interrupted_) throw py::error_already_set();
    if (end == md::RunEnd::Finished && files_ && !written_) {
      summary_ = files_->finish(*run_);
      written_ = true;
    }
    return end == md::RunEnd::Finished ? "finished" : "stopped";
  }

  void stop() { stop_requested_ = true; }
  [[nodiscard]] double time() const { return run_->simulation().time(); }
  [[nodiscard]] bool finished() const { return run_->finished(); }
  [[nodiscard]] py::dict counts() const { return counts_arrays(run_->record().counts); }
  [[nodiscard]] py::dict crossings() const { return crossings_arrays(observer_.crossings); }
  [[nodiscard]] py::dict profiles() const {
    const auto& box = run_->box();
    return profile_arrays(run_->record().profiles, box.compartment_length * box.Y);
  }
  // summary.json's content as JSON text: that written to `out` once finished, else computed now.
  [[nodiscard]] std::string summary_json() const {
    if (written_) return summary_.dump();
    return run_summary(run_->config(), run_->record().counts, "md", md_run_stats(*run_, run_->wall_seconds())).dump();
  }

 private:
  std::unique_ptr<md::Run> run_;
  std::unique_ptr<MdRunFiles> files_;
  PythonObserver observer_;
  bool stop_requested_ = false, interrupted_ = false, written_ = false;
  nlohmann::json summary_;
};

// A flux-model run: counts and summary.json text; with `out`, the files of `granclock flux --out`
// (without the figure).
py::tuple run_flux(const Config& cfg, const std::optional<std::string>& out) {
  flux::FluxRunResult res;
  {
    const py::gil_scoped_release release;
    res = flux::run_flux_model(cfg, flux::make_flux_law(cfg));
  }
  const std::string model = "flux:" + to_string(cfg.flux.law);
  const auto summary = out ? write_run_outputs(*out, cfg, res.counts, model, flux_run_stats(res.stats))
                           : run_summary(cfg, res.counts, model, flux_run_stats(res.stats));
  return py::make_tuple(counts_arrays(res.counts), summary.dump());
}

}  // namespace
}  // namespace granclock::python

PYBIND11_MODULE(_core, m) {
  using namespace granclock;
  using namespace granclock::python;
  m.doc() = "granclock's C++ core; use the granclock package, not this module";
  static py::exception<ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  py::register_exception_translator(
      [](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param): pybind11's translator type
        try {
          if (p) std::rethrow_exception(p);
        } catch (const ConfigError& e) {
          config_error(e.what());
        } catch (const std::invalid_argument& e) {  // the MD's own checks name the key as well
          config_error(e.what());
        }
      });

  py::class_<Config>(m, "Config")
      .def(
          "toml", [](const Config& c) { return resolved_toml(c); }, "the resolved configuration (every key)");
  m.def("load_config", &load, py::arg("file") = py::none(), py::arg("overrides") = std::vector<std::string>{},
        py::arg("text") = py::none());

  py::class_<PyMdRun>(m, "MdRun")
      .def(py::init<const Config&, const std::optional<std::string>&>(), py::arg("config"), py::arg("out") = py::none())
      .def("run", &PyMdRun::run, py::arg("on_sample") = py::none())
      .def("stop", &PyMdRun::stop)
      .def_property_readonly("time", &PyMdRun::time)
      .def_property_readonly("finished", &PyMdRun::finished)
      .def("counts", &PyMdRun::counts)
      .def("crossings", &PyMdRun::crossings)
      .def("profiles", &PyMdRun::profiles)
      .def("summary_json", &PyMdRun::summary_json);

  m.def("run_flux", &run_flux, py::arg("config"), py::arg("out") = py::none());
  m.def("read_counts", [](const std::string& f) { return counts_arrays(read_counts_csv(f)); });
  m.def("read_crossings", [](const std::string& f) { return crossings_arrays(read_crossings_csv(f)); });
  // The run directory's file names (io/OutputLayout.hpp, the one source).
  m.def("file_names", [] {
    py::dict d;
    for (const auto& [key, f] : {std::pair{"config", layout::kConfig},
                                 {"counts", layout::kCounts},
                                 {"summary", layout::kSummary},
                                 {"crossings", layout::kCrossings},
                                 {"profiles", layout::kProfiles},
                                 {"snapshots", layout::kSnapshots},
                                 {"checkpoint", layout::kCheckpoint}})
      d[key] = f.name;
    return d;
  });
}
