#include "convert.hpp"

#include <pybind11/numpy.h>

#include <fstream>
#include <sstream>
#include <variant>

#include "enskog/core/error.hpp"
#include "enskog/serial/csv_table.hpp"

namespace enskog::python {

namespace {

std::string text_of(py::handle value) { return py::repr(value).cast<std::string>(); }

using Value = std::variant<bool, std::int64_t, double, std::string, toml::array, toml::table>;

// Inserts a converted value into a table or an array (every TOML type is its own C++ type).
void insert(toml::table& table, const std::string& name, Value&& value) {
  std::visit([&](auto&& v) { table.insert_or_assign(name, std::move(v)); }, std::move(value));
}
void append(toml::array& array, Value&& value) {
  std::visit([&](auto&& v) { array.push_back(std::move(v)); }, std::move(value));
}

Value convert_value(py::handle value, const std::string& key) {
  // numpy scalars and arrays (np.float64 is a float already, np.int64 and np.bool_ are not).
  if (!py::isinstance<py::str>(value) && !py::isinstance<py::list>(value) && !py::isinstance<py::dict>(value) &&
      py::hasattr(value, "tolist") && py::hasattr(value, "dtype")) {
    const py::object plain = value.attr("tolist")();
    return convert_value(plain, key);
  }
  // bool before int: True is an int to Python.
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    int overflow = 0;
    const long long v = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
    if (overflow != 0) throw Error(key, text_of(value), "does not fit a 64-bit integer");
    return static_cast<std::int64_t>(v);
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::hasattr(value, "__fspath__")) return py::module_::import("os").attr("fspath")(value).cast<std::string>();
  if (py::isinstance<py::dict>(value)) return dict_to_toml(value.cast<py::dict>(), key);
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    toml::array array;
    std::size_t index = 0;
    for (const py::handle item : value) {
      const std::string item_key = key + "[" + std::to_string(index++) + "]";
      if (item.is_none()) throw Error(item_key, "None", "a list cannot hold None");
      append(array, convert_value(item, item_key));
    }
    return array;
  }
  throw Error(key, text_of(value), "is not a config value (use a number, bool, str, list or dict)");
}

}  // namespace

toml::table dict_to_toml(const py::dict& dict, const std::string& prefix) {
  toml::table table;
  for (const auto& [k, value] : dict) {
    if (!py::isinstance<py::str>(k)) {
      throw Error(prefix.empty() ? text_of(k) : prefix + "." + text_of(k), text_of(value),
                  "config keys must be strings");
    }
    const auto name = k.cast<std::string>();
    if (value.is_none()) continue;  // the key's default
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    insert(table, name, convert_value(value, key));
  }
  return table;
}

namespace {

py::object toml_to_python(const toml::node& node) {
  if (const auto* t = node.as_table()) return toml_to_dict(*t);
  if (const auto* a = node.as_array()) {
    py::list list;
    for (const auto& item : *a) list.append(toml_to_python(item));
    return list;
  }
  if (const auto* v = node.as_integer()) return py::int_(v->get());
  if (const auto* v = node.as_floating_point()) return py::float_(v->get());
  if (const auto* v = node.as_boolean()) return py::bool_(v->get());
  if (const auto* v = node.as_string()) return py::str(v->get());
  // Dates and times (no config key has one): their TOML text.
  std::ostringstream s;
  node.visit([&](const auto& v) { s << v; });
  return py::str(s.str());
}

}  // namespace

py::dict toml_to_dict(const toml::table& table) {
  py::dict dict;
  for (const auto& [key, node] : table) dict[py::str(std::string(key.str()))] = toml_to_python(node);
  return dict;
}

py::object json_to_python(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [k, v] : value.items()) dict[py::str(k)] = json_to_python(v);
      return dict;
    }
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& v : value) list.append(json_to_python(v));
      return list;
    }
    case nlohmann::json::value_t::string:
      return py::str(value.get<std::string>());
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.get<double>());
    default:  // null (also a NaN the summary could not write), discarded
      return py::none();
  }
}

py::dict read_csv_columns(const std::filesystem::path& path) {
  const CsvTable table(path);
  py::dict columns;
  for (const auto& name : table.names()) {
    const auto& values = table.column(name);
    columns[py::str(name)] = py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
  }
  return columns;
}

}  // namespace enskog::python
