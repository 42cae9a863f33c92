#include "skeleton/character_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/error.h"

namespace shaker {

namespace {

const char* const kColumns[] = {"name",     "parent",     "group",    "type",     "axes",
                                "offset_x", "offset_y",   "offset_z", "mass_kg",  "shape",
                                "extent_x", "extent_y",   "extent_z", "centre_x", "centre_y",
                                "centre_z", "limits_deg", "mirror"};
constexpr int kColumnCount = 18;

struct Cell {
  std::string_view text;
  int column;
};

std::vector<Cell> split_tabs(std::string_view line) {
  std::vector<Cell> cells;
  size_t start = 0;
  for (;;) {
    const size_t tab = line.find('\t', start);
    cells.push_back({line.substr(start, tab == std::string_view::npos ? line.npos : tab - start),
                     int(start) + 1});
    if (tab == std::string_view::npos) break;
    start = tab + 1;
  }
  return cells;
}

double parse_number(const Cell& c, const SourceLocation& row) {
  double v = 0.0;
  const char* b = c.text.data();
  const char* e = b + c.text.size();
  const auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) {
    throw Error({row.file, row.line, c.column},
                "expected a number, found " + describe_token(c.text));
  }
  return v;
}

JointType parse_type(const Cell& c, const SourceLocation& row) {
  static const std::vector<std::string> names = {"rigid6", "hinge1", "pivot2", "ball3", "elbow2"};
  static const JointType types[] = {JointType::kRigidBody, JointType::kHinge, JointType::kPivot,
                                    JointType::kBallSocket, JointType::kElbow};
  for (size_t i = 0; i < names.size(); ++i) {
    if (c.text == names[i]) return types[i];
  }
  throw Error({row.file, row.line, c.column},
              "expected a joint type (rigid6, hinge1, pivot2, ball3, elbow2), found " +
                  describe_token(c.text) + did_you_mean(c.text, names));
}

int axis_index(char a) { return a == 'x' ? 0 : a == 'y' ? 1 : a == 'z' ? 2 : -1; }

// "x:-20:35 z:-35:35" or "twist:-35:35 sx:-25:50 sz:-30:30" into the joint's limits (radians).
void parse_limits(const Cell& c, const SourceLocation& row, Joint& j) {
  if (j.type == JointType::kRigidBody) {
    if (c.text != "-")
      throw Error({row.file, row.line, c.column}, "a rigid6 joint has no limits: expected '-'");
    return;
  }
  std::vector<std::string> expected;
  if (j.type == JointType::kBallSocket) {
    expected = {"twist", "sx", "sz"};
  } else {
    for (int i = 0; i < dof_count(j.type); ++i)
      expected.push_back(std::string(1, "xyz"[j.axes[i]]));
  }
  size_t pos = 0;
  for (size_t k = 0; k < expected.size(); ++k) {
    while (pos < c.text.size() && c.text[pos] == ' ') ++pos;
    const size_t end = std::min(c.text.find(' ', pos), c.text.size());
    const std::string_view item = c.text.substr(pos, end - pos);
    const SourceLocation at{row.file, row.line, c.column + int(pos)};
    const size_t c1 = item.find(':');
    const size_t c2 = c1 == item.npos ? item.npos : item.find(':', c1 + 1);
    if (c2 == item.npos || item.substr(0, c1) != expected[k]) {
      throw Error(at, "expected '" + expected[k] + ":min:max', found " + describe_token(item));
    }
    const double lo =
        parse_number({item.substr(c1 + 1, c2 - c1 - 1), at.column + int(c1) + 1}, row);
    const double hi = parse_number({item.substr(c2 + 1), at.column + int(c2) + 1}, row);
    if (lo > hi) throw Error(at, "limit minimum " + std::string(item) + " exceeds its maximum");
    j.limits[k] = {lo * kDegToRad, hi * kDegToRad};
    pos = end;
  }
  while (pos < c.text.size() && c.text[pos] == ' ') ++pos;
  if (pos != c.text.size()) {
    throw Error({row.file, row.line, c.column + int(pos)}, "unexpected text after the limits");
  }
}

// Shortest fixed notation with at least two decimals that reproduces v ("0" for zero), the
// style of humanoid.tsv.
std::string format_length(double v) {
  if (v == 0.0) return "0";
  char buf[64];
  for (int d = 2; d <= 12; ++d) {
    std::snprintf(buf, sizeof buf, "%.*f", d, v);
    if (std::fabs(std::strtod(buf, nullptr) - v) < 1e-12) break;
  }
  return buf;
}

std::string format_degrees(double radians) {
  const double deg = radians * kRadToDeg;
  const double r = std::round(deg);
  char buf[64];
  if (std::fabs(deg - r) < 1e-9) {
    std::snprintf(buf, sizeof buf, "%d", int(r));
  } else {
    std::snprintf(buf, sizeof buf, "%.6g", deg);
  }
  return buf;
}

}  // namespace

CharacterTable parse_character_table(std::string_view text, const std::string& source,
                                     const std::vector<std::string>& group_order) {
  CharacterTable table;
  std::vector<std::vector<Cell>> rows;
  std::vector<int> row_lines;
  std::vector<std::string> lines_storage;
  bool header_seen = false;
  int line_no = 0;
  size_t pos = 0;
  std::vector<std::string_view> lines;
  while (pos <= text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == text.npos) nl = text.size();
    std::string_view line = text.substr(pos, nl - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    pos = nl + 1;
  }
  for (std::string_view line : lines) {
    ++line_no;
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (!header_seen) table.preamble += std::string(line) + "\n";
      continue;
    }
    auto cells = split_tabs(line);
    if (!header_seen) {
      header_seen = true;
      for (int k = 0; k < kColumnCount; ++k) {
        if (int(cells.size()) <= k || cells[k].text != kColumns[k]) {
          throw Error({source, line_no, k < int(cells.size()) ? cells[k].column : 1},
                      std::string("expected the header column '") + kColumns[k] + "'");
        }
      }
      continue;
    }
    if (int(cells.size()) != kColumnCount) {
      throw Error({source, line_no, 1}, "expected " + std::to_string(kColumnCount) +
                                            " tab-separated columns, found " +
                                            std::to_string(cells.size()));
    }
    rows.push_back(std::move(cells));
    row_lines.push_back(line_no);
  }
  if (rows.empty()) throw Error({source, line_no, 0}, "expected at least one bodypart row");

  std::map<std::string, int, std::less<>> index;
  for (size_t r = 0; r < rows.size(); ++r) {
    const std::string name(rows[r][0].text);
    if (!index.emplace(name, int(r)).second) {
      throw Error({source, row_lines[r], 1}, "duplicate bodypart " + describe_token(name));
    }
  }
  std::vector<std::string> names;
  for (const auto& r : rows) names.emplace_back(r[0].text);
  table.group_names = group_order;
  for (size_t r = 0; r < rows.size(); ++r) {
    const auto& c = rows[r];
    const SourceLocation row{source, row_lines[r], 0};
    Bodypart b;
    b.name = std::string(c[0].text);
    if (c[1].text == "-") {
      b.parent = -1;
    } else {
      auto it = index.find(c[1].text);
      if (it == index.end() || it->second >= int(r)) {
        throw Error({source, row.line, c[1].column},
                    "expected the name of an earlier bodypart as parent, found " +
                        describe_token(c[1].text) + did_you_mean(c[1].text, names));
      }
      b.parent = it->second;
    }
    const std::string group(c[2].text);
    auto g = std::find(table.group_names.begin(), table.group_names.end(), group);
    if (g == table.group_names.end()) {
      if (!group_order.empty()) {
        throw Error(
            {source, row.line, c[2].column},
            "unknown bodypart-group " + describe_token(group) + did_you_mean(group, group_order));
      }
      table.group_names.push_back(group);
      g = table.group_names.end() - 1;
    }
    b.group = int(g - table.group_names.begin());
    b.joint.type = parse_type(c[3], row);
    const int rot = rotation_dof_count(b.joint.type);
    if (b.joint.type == JointType::kHinge || b.joint.type == JointType::kPivot ||
        b.joint.type == JointType::kElbow) {
      const std::string_view ax = c[4].text;
      const bool ok = rot == 1 ? ax.size() == 1 && axis_index(ax[0]) >= 0
                               : ax.size() == 3 && ax[1] == ',' && axis_index(ax[0]) >= 0 &&
                                     axis_index(ax[2]) >= 0 && ax[0] != ax[2];
      if (!ok) {
        throw Error({source, row.line, c[4].column},
                    std::string("expected ") +
                        (rot == 1 ? "one axis (x, y or z)" : "two different axes like 'x,z'") +
                        ", found " + describe_token(ax));
      }
      b.joint.axes[0] = axis_index(ax[0]);
      if (rot == 2) b.joint.axes[1] = axis_index(ax[2]);
      if (b.joint.type == JointType::kElbow && (b.joint.axes[0] != 0 || b.joint.axes[1] != 1)) {
        throw Error({source, row.line, c[4].column},
                    "an elbow2 joint bends about x then twists about y: expected 'x,y'");
      }
    } else if (c[4].text != "-") {
      throw Error({source, row.line, c[4].column}, "expected '-' (this joint type takes no axes)");
    }
    b.offset = Vec3(parse_number(c[5], row), parse_number(c[6], row), parse_number(c[7], row));
    b.mass = parse_number(c[8], row);
    if (!(b.mass > 0.0)) throw Error({source, row.line, c[8].column}, "expected a positive mass");
    if (c[9].text == "ellipsoid") {
      b.shape.kind = ShapeKind::kEllipsoid;
    } else if (c[9].text == "box") {
      b.shape.kind = ShapeKind::kBox;
    } else if (c[9].text == "capsule") {
      b.shape.kind = ShapeKind::kCapsule;
    } else {
      throw Error(
          {source, row.line, c[9].column},
          "expected a shape (ellipsoid, box or capsule), found " + describe_token(c[9].text));
    }
    b.shape.extent =
        Vec3(parse_number(c[10], row), parse_number(c[11], row), parse_number(c[12], row));
    b.shape.centre =
        Vec3(parse_number(c[13], row), parse_number(c[14], row), parse_number(c[15], row));
    parse_limits(c[16], row, b.joint);
    auto m = index.find(c[17].text);
    if (m == index.end()) {
      throw Error({source, row.line, c[17].column}, "unknown mirror bodypart " +
                                                        describe_token(c[17].text) +
                                                        did_you_mean(c[17].text, names));
    }
    b.mirror = m->second;
    table.bodyparts.push_back(std::move(b));
  }
  return table;
}

std::string format_character_table(const CharacterModel& model, std::string_view preamble) {
  std::string out(preamble);
  for (int k = 0; k < kColumnCount; ++k) {
    out += kColumns[k];
    out += k + 1 < kColumnCount ? '\t' : '\n';
  }
  for (const Bodypart& b : model.bodyparts()) {
    std::vector<std::string> c;
    c.push_back(b.name);
    c.push_back(b.parent < 0 ? "-" : model.bodypart(b.parent).name);
    c.push_back(model.group_name(b.group));
    c.push_back(joint_type_name(b.joint.type));
    const int rot = rotation_dof_count(b.joint.type);
    std::string axes = "-";
    if (b.joint.type != JointType::kRigidBody && b.joint.type != JointType::kBallSocket) {
      axes = std::string(1, "xyz"[b.joint.axes[0]]);
      if (rot == 2) axes += std::string(",") + "xyz"[b.joint.axes[1]];
    }
    c.push_back(axes);
    for (int i = 0; i < 3; ++i) c.push_back(format_length(b.offset[i]));
    c.push_back(format_length(b.mass));
    c.push_back(shape_kind_name(b.shape.kind));
    for (int i = 0; i < 3; ++i) c.push_back(format_length(b.shape.extent[i]));
    for (int i = 0; i < 3; ++i) c.push_back(format_length(b.shape.centre[i]));
    std::string limits = "-";
    if (b.joint.type != JointType::kRigidBody) {
      limits.clear();
      for (int i = 0; i < rot; ++i) {
        if (i) limits += ' ';
        limits += dof_name(b.joint, i) + ":" + format_degrees(b.joint.limits[i].min) + ":" +
                  format_degrees(b.joint.limits[i].max);
      }
    }
    c.push_back(limits);
    c.push_back(model.bodypart(b.mirror).name);
    for (size_t k = 0; k < c.size(); ++k) {
      out += c[k];
      out += k + 1 < c.size() ? '\t' : '\n';
    }
  }
  return out;
}

}  // namespace shaker
