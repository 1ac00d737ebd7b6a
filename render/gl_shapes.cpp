#include "render/gl_shapes.h"

#include <GL/gl.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace xquad {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Two unit vectors perpendicular to `axis` (unit) and to each other.
void Perpendiculars(const Eigen::Vector3d& axis, Eigen::Vector3d* a, Eigen::Vector3d* b) {
  const Eigen::Vector3d helper = std::abs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  *a = axis.cross(helper).normalized();
  *b = axis.cross(*a);
}

}  // namespace

void Color(const Rgb& c, float alpha) { glColor4f(c.r, c.g, c.b, alpha); }
void Vertex(const Eigen::Vector3d& v) { glVertex3d(v.x(), v.y(), v.z()); }
void Normal(const Eigen::Vector3d& n) { glNormal3d(n.x(), n.y(), n.z()); }

void DrawBar(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& up, double width,
             double height) {
  const Eigen::Vector3d along = (b - a).normalized();
  const Eigen::Vector3d side = along.cross(up).normalized() * (width / 2.0);
  const Eigen::Vector3d lift = up.normalized() * (height / 2.0);
  const Eigen::Vector3d c[8] = {a - side - lift, a + side - lift, a + side + lift, a - side + lift,
                                b - side - lift, b + side - lift, b + side + lift, b - side + lift};
  const int faces[6][4] = {{3, 2, 6, 7}, {0, 4, 5, 1}, {1, 5, 6, 2}, {0, 3, 7, 4}, {4, 7, 6, 5}, {0, 1, 2, 3}};
  glBegin(GL_QUADS);
  for (const auto& face : faces) {
    const Eigen::Vector3d n = (c[face[1]] - c[face[0]]).cross(c[face[2]] - c[face[0]]).normalized();
    Normal(n);
    for (int k : face) Vertex(c[k]);
  }
  glEnd();
}

void DrawTube(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, bool cone) {
  if ((b - a).norm() < 1e-9) return;  // no axis to draw around
  const Eigen::Vector3d axis = (b - a).normalized();
  Eigen::Vector3d e1, e2;
  Perpendiculars(axis, &e1, &e2);
  constexpr int kSides = 16;
  glBegin(GL_TRIANGLE_STRIP);
  for (int k = 0; k <= kSides; ++k) {
    const double ang = 2.0 * kPi * k / kSides;
    const Eigen::Vector3d radial = std::cos(ang) * e1 + std::sin(ang) * e2;
    Normal(cone ? (radial + axis * 0.5).normalized() : radial);
    Vertex(a + radius * radial);
    Vertex(cone ? b : Eigen::Vector3d(b + radius * radial));
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);  // the base cap
  Normal(-axis);
  Vertex(a);
  for (int k = 0; k <= kSides; ++k) {
    const double ang = -2.0 * kPi * k / kSides;
    Vertex(a + radius * (std::cos(ang) * e1 + std::sin(ang) * e2));
  }
  glEnd();
}

void DrawSphere(const Eigen::Vector3d& center, double radius) {
  constexpr int kStacks = 12, kSlices = 20;
  for (int i = 0; i < kStacks; ++i) {
    const double lat0 = kPi * (-0.5 + static_cast<double>(i) / kStacks);
    const double lat1 = kPi * (-0.5 + static_cast<double>(i + 1) / kStacks);
    glBegin(GL_TRIANGLE_STRIP);
    for (int k = 0; k <= kSlices; ++k) {
      const double lon = 2.0 * kPi * k / kSlices;
      for (double lat : {lat1, lat0}) {
        const Eigen::Vector3d n(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
        Normal(n);
        Vertex(center + radius * n);
      }
    }
    glEnd();
  }
}

void DrawArrow(const Eigen::Vector3d& tail, const Eigen::Vector3d& head, double radius) {
  const double len = (head - tail).norm();
  if (len < 1e-3) return;
  const Eigen::Vector3d dir = (head - tail) / len;
  const double cone = std::min(6.0 * radius, 0.6 * len);
  if (len - cone > 1e-4) DrawTube(tail, head - dir * cone, radius, false);
  DrawTube(head - dir * cone, head, 2.5 * radius, true);
}

void DrawDisc(const Eigen::Vector3d& center, double radius, const Rgb& color, float fill_alpha) {
  constexpr int kSegments = 48;
  Color(color, fill_alpha);
  glBegin(GL_TRIANGLE_FAN);
  Vertex(center);
  for (int k = 0; k <= kSegments; ++k) {
    const double ang = 2.0 * kPi * k / kSegments;
    Vertex(center + radius * Eigen::Vector3d(std::cos(ang), std::sin(ang), 0.0));
  }
  glEnd();
  Color(color, 1.0f);
  glBegin(GL_LINE_LOOP);
  for (int k = 0; k < kSegments; ++k) {
    const double ang = 2.0 * kPi * k / kSegments;
    Vertex(center + radius * Eigen::Vector3d(std::cos(ang), std::sin(ang), 0.0));
  }
  glEnd();
}

}  // namespace xquad
