#include "skate/evaluation/log_schema.h"

#include <charconv>

namespace skate::evaluation::logs {

void AppendNumber(double v, std::string* out) {
  char buffer[32];  // the shortest form of a double is at most 24 characters
  buffer[0] = ',';
  const std::to_chars_result r = std::to_chars(buffer + 1, buffer + sizeof(buffer), v);
  out->append(buffer, static_cast<size_t>(r.ptr - buffer));
}

void AppendInteger(long long v, std::string* out) {
  char buffer[24];
  buffer[0] = ',';
  const std::to_chars_result r = std::to_chars(buffer + 1, buffer + sizeof(buffer), v);
  out->append(buffer, static_cast<size_t>(r.ptr - buffer));
}

namespace {

constexpr const char* kVectorAxes[] = {"_x", "_y", "_z"};
constexpr const char* kQuaternionAxes[] = {"_w", "_x", "_y", "_z"};

void AppendField(const Field& field, std::string_view who, std::vector<std::string>* out) {
  for (int a = 0; a < field.width(); ++a) out->push_back(ColumnName(field, who, a));
}

}  // namespace

std::string ColumnName(const Field& field, std::string_view who, int axis) {
  std::string name;
  if (field.repeat == Repeat::kPerLeg) {
    name.append(who).append("_");
  }
  name.append(field.name);
  if (field.repeat == Repeat::kPerJoint) name.append("_").append(who);
  if (field.shape == Shape::kVector3) name.append(kVectorAxes[axis]);
  if (field.shape == Shape::kQuaternion) name.append(kQuaternionAxes[axis]);
  return name;
}

std::vector<std::string> ColumnNames(const LogFile& log, const std::vector<std::string>& joints,
                                     const std::vector<std::string>& legs) {
  std::vector<std::string> names;
  const auto& fields = log.fields;
  for (size_t f = 0; f < fields.size();) {
    if (fields[f].repeat == Repeat::kOnce) {
      AppendField(fields[f++], {}, &names);
    } else if (fields[f].repeat == Repeat::kPerJoint) {
      for (const std::string& j : joints) AppendField(fields[f], j, &names);
      ++f;
    } else {  // a block of consecutive per-leg fields, leg-major
      size_t end = f;
      while (end < fields.size() && fields[end].repeat == Repeat::kPerLeg) ++end;
      for (const std::string& leg : legs) {
        for (size_t b = f; b < end; ++b) AppendField(fields[b], leg, &names);
      }
      f = end;
    }
  }
  return names;
}

std::string Header(const LogFile& log, const std::vector<std::string>& joints,
                   const std::vector<std::string>& legs) {
  std::string header;
  for (const std::string& name : ColumnNames(log, joints, legs)) {
    if (!header.empty()) header.push_back(',');
    header.append(name);
  }
  header.push_back('\n');
  return header;
}

int ColumnNumber(const LogFile& log, const Field& field, std::string_view who,
                 const std::vector<std::string>& joints, const std::vector<std::string>& legs) {
  const std::vector<std::string> names = ColumnNames(log, joints, legs);
  const std::string name = ColumnName(field, who, 0);
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i) + 1;
  }
  return 0;
}

}  // namespace skate::evaluation::logs
