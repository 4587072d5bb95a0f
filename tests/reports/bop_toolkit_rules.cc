#include "tests/reports/bop_toolkit_rules.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace photomodel::testing {
namespace {

std::vector<std::string> SplitAt(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : text) {
    if (c == sep) {
      parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  parts.push_back(part);
  return parts;
}

std::vector<std::string> SplitWhitespace(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> parts;
  for (std::string p; in >> p;) parts.push_back(p);
  return parts;
}

std::string Strip(const std::string& text) {
  size_t a = 0, b = text.size();
  while (a < b && std::isspace(static_cast<unsigned char>(text[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(text[b - 1]))) --b;
  return text.substr(a, b - a);
}

// Python int(str): surrounding white space, an optional sign, digits (single '_' between them).
long PythonInt(const std::string& field) {
  const std::string s = Strip(field);
  if (!std::regex_match(s, std::regex(R"([+-]?[0-9]+(_[0-9]+)*)")))
    throw std::invalid_argument("invalid literal for int(): '" + field + "'");
  std::string digits;
  for (char c : s)
    if (c != '_') digits += c;
  return std::stol(digits);
}

// Python float(str): surrounding white space, a decimal literal, inf / infinity / nan.
double PythonFloat(const std::string& field) {
  const std::string s = Strip(field);
  static const std::regex number(
      R"([+-]?(([0-9]+(_[0-9]+)*)?\.?[0-9]+(_[0-9]+)*([eE][+-]?[0-9]+)?|[0-9]+\.|inf|infinity|nan))",
      std::regex::icase);
  if (!std::regex_match(s, number))
    throw std::invalid_argument("could not convert string to float: '" + field + "'");
  std::string plain;
  for (char c : s)
    if (c != '_') plain += c;
  return std::strtod(plain.c_str(), nullptr);
}

template <int N>
Eigen::Matrix<double, N, 1> Floats(const std::string& field, const char* what) {
  const auto parts = SplitWhitespace(field);
  if (parts.size() != N)
    throw std::invalid_argument(std::string("cannot reshape ") + std::to_string(parts.size()) +
                                " values into " + what);
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = PythonFloat(parts[static_cast<size_t>(i)]);
  return v;
}

}  // namespace

ParsedResultName ParseResultFilename(const std::string& path) {
  ParsedResultName p;
  const std::string base = path.substr(path.find_last_of('/') == std::string::npos
                                           ? 0
                                           : path.find_last_of('/') + 1);
  const auto dotted = SplitAt(base, '.');
  p.result_name = dotted[0];
  for (size_t i = 1; i < dotted.size(); ++i) p.ext += (i > 1 ? "." : "") + dotted[i];
  const auto info = SplitAt(p.result_name, '_');
  p.method = info[0];
  if (info.size() < 2) {
    p.error = "IndexError: no '_' after the method in \"" + base + "\"";
    return p;
  }
  const auto dataset_info = SplitAt(info[1], '-');
  p.dataset = dataset_info[0];
  if (dataset_info.size() < 2) {
    p.error = "IndexError: no '-SPLIT' after the dataset in \"" + base + "\"";
    return p;
  }
  p.split = dataset_info[1];
  if (dataset_info.size() > 2) p.split_type = dataset_info[2];
  return p;
}

BopCheck CheckBopResults(const std::string& csv_text) {
  BopCheck check;
  const std::string header = "scene_id,im_id,obj_id,score,R,t,time";
  try {
    // Python's line iteration: each line keeps its '\n'; a last line may lack it.
    std::vector<std::string> lines;
    size_t start = 0;
    while (start < csv_text.size()) {
      const size_t end = csv_text.find('\n', start);
      lines.push_back(csv_text.substr(start, end == std::string::npos ? std::string::npos
                                                                      : end - start + 1));
      if (end == std::string::npos) break;
      start = end + 1;
    }
    for (size_t i = 0; i < lines.size(); ++i) {
      if (i == 0 && lines[i].find(header) != std::string::npos) continue;
      const auto elems = SplitAt(lines[i], ',');
      if (elems.size() != 7)
        throw std::invalid_argument("A line does not have 7 comma-sep. elements: " + lines[i]);
      BopResultRow row;
      row.scene_id = PythonInt(elems[0]);
      row.im_id = PythonInt(elems[1]);
      row.obj_id = PythonInt(elems[2]);
      row.score = PythonFloat(elems[3]);
      const auto r = Floats<9>(elems[4], "shape (3,3)");
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) row.R(a, b) = r[3 * a + b];
      row.t = Floats<3>(elems[5], "shape (3,1)");
      row.time = PythonFloat(elems[6]);
      check.rows.push_back(row);
    }
  } catch (const std::exception& e) {
    check.message = std::string("Error when loading BOP results: ") + e.what();
    return check;
  }
  if (check.rows.empty()) {
    check.message = "Empty results";
    return check;
  }
  std::map<std::pair<long, long>, double> times;
  for (const auto& row : check.rows) {
    const auto [it, fresh] = times.emplace(std::make_pair(row.scene_id, row.im_id), row.time);
    if (!fresh && std::abs(it->second - row.time) > 0.001) {
      check.message = "The running time for scene " + std::to_string(row.scene_id) +
                      " and image " + std::to_string(row.im_id) +
                      " is not the same for all estimates.";
      return check;
    }
  }
  check.passed = true;
  check.message = "OK";
  return check;
}

int MaxEstimatesPerTarget(const std::vector<BopResultRow>& rows) {
  std::map<std::tuple<long, long, long>, int> count;
  int most = 0;
  for (const auto& r : rows) most = std::max(most, ++count[{r.scene_id, r.im_id, r.obj_id}]);
  return most;
}

std::vector<Symmetry> SymmetryTransformations(const Json& model_info) {
  std::vector<Symmetry> syms = {{Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()}};
  if (!model_info.contains("symmetries_discrete")) return syms;
  for (const auto& s : model_info["symmetries_discrete"]) {
    if (s.size() != 16) throw std::invalid_argument("a symmetry is not 16 numbers");
    Symmetry sym;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) sym.R(i, j) = s[static_cast<size_t>(4 * i + j)].get<double>();
      sym.t[i] = s[static_cast<size_t>(4 * i + 3)].get<double>();
    }
    syms.push_back(sym);
  }
  return syms;
}

double ToolkitMssd(const Eigen::Matrix3d& Re, const Eigen::Vector3d& te,
                   const Eigen::Matrix3d& Rg, const Eigen::Vector3d& tg,
                   const std::vector<Eigen::Vector3d>& pts, const std::vector<Symmetry>& syms) {
  double best = INFINITY;
  for (const auto& s : syms) {
    const Eigen::Matrix3d r = Rg * s.R;
    const Eigen::Vector3d t = Rg * s.t + tg;
    double worst = 0;
    for (const auto& x : pts) worst = std::max(worst, ((Re * x + te) - (r * x + t)).norm());
    best = std::min(best, worst);
  }
  return best;
}

double ToolkitMspd(const Eigen::Matrix3d& Re, const Eigen::Vector3d& te,
                   const Eigen::Matrix3d& Rg, const Eigen::Vector3d& tg, const Eigen::Matrix3d& K,
                   const std::vector<Eigen::Vector3d>& pts, const std::vector<Symmetry>& syms) {
  const auto project = [&](const Eigen::Vector3d& p) -> Eigen::Vector2d {
    const Eigen::Vector3d h = K * p;
    return h.head<2>() / h.z();
  };
  double best = INFINITY;
  for (const auto& s : syms) {
    const Eigen::Matrix3d r = Rg * s.R;
    const Eigen::Vector3d t = Rg * s.t + tg;
    double worst = 0;
    for (const auto& x : pts)
      worst = std::max(worst, (project(Re * x + te) - project(r * x + t)).norm());
    best = std::min(best, worst);
  }
  return best;
}

std::vector<Eigen::Vector3d> LoadPlyVertices(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  size_t count = 0;
  std::vector<std::string> props;
  bool in_vertex = false;
  while (std::getline(in, line)) {
    if (line.rfind("element vertex", 0) == 0) {
      count = std::stoul(SplitWhitespace(line).back());
      in_vertex = true;
    } else if (line.rfind("element", 0) == 0) {
      in_vertex = false;
    } else if (line.rfind("property", 0) == 0 && in_vertex) {
      props.push_back(SplitWhitespace(line).back());
    } else if (line.rfind("end_header", 0) == 0) {
      break;
    }
  }
  std::vector<Eigen::Vector3d> pts;
  for (size_t i = 0; i < count && std::getline(in, line); ++i) {
    const auto v = SplitWhitespace(line);
    Eigen::Vector3d p;
    for (size_t k = 0; k < props.size() && k < v.size(); ++k) {
      if (props[k] == "x") p.x() = PythonFloat(v[k]);
      if (props[k] == "y") p.y() = PythonFloat(v[k]);
      if (props[k] == "z") p.z() = PythonFloat(v[k]);
    }
    pts.push_back(p);
  }
  if (pts.size() != count) throw std::runtime_error(path + ": fewer vertices than declared");
  return pts;
}

Eigen::Matrix3d Matrix3FromJson(const Json& values) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = values.at(static_cast<size_t>(3 * i + j)).get<double>();
  return m;
}

Eigen::Vector3d Vector3FromJson(const Json& values) {
  return {values.at(0).get<double>(), values.at(1).get<double>(), values.at(2).get<double>()};
}

}  // namespace photomodel::testing
