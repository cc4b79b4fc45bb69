// Conversions between Python objects and the library's TOML and JSON values, so that a
// config can be written as nested dicts and a summary comes back as one.
#pragma once

#include <pybind11/pybind11.h>
#include <toml++/toml.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace enskog::python {

namespace py = pybind11;

// {"system": {"phi": 0.3}, ...} as a TOML table: bool, int (int64), float, str (and
// os.PathLike), lists of these and nested dicts keep their types; numpy scalars and
// arrays count as the Python values of .tolist(); a None value leaves its key out (the
// default). Anything else is an enskog::Error that names the key ("system.phi").
toml::table dict_to_toml(const py::dict& dict, const std::string& prefix = "");

// A TOML table as nested dicts of int, float, bool, str and lists.
py::dict toml_to_dict(const toml::table& table);

// JSON as Python values (objects -> dict, arrays -> list, null -> None).
py::object json_to_python(const nlohmann::json& value);

// The columns of a CSV file with a header line, by name in header order, each a float64
// numpy array (enskog::CsvTable: a non-numeric cell reads as NaN).
py::dict read_csv_columns(const std::filesystem::path& path);

}  // namespace enskog::python
