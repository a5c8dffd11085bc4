#include "hsri3d/mechanics/rotation.h"

#include <algorithm>
#include <cmath>

namespace hsri3d {

namespace {

// (2.3.3) written out, with c/s of yaw (y), pitch (t), roll (r).
Mat3 matrix(double cy, double sy, double ct, double st, double cr, double sr) {
  Mat3 A;
  A << cy * ct, sy * ct, -st,                                   //
      cy * st * sr - sy * cr, sy * st * sr + cy * cr, ct * sr,  //
      cy * st * cr + sy * sr, sy * st * cr - cy * sr, ct * cr;
  return A;
}

}  // namespace

Mat3 euler_matrix(const Vec3& a) {
  return matrix(std::cos(a[0]), std::sin(a[0]), std::cos(a[1]), std::sin(a[1]), std::cos(a[2]),
                std::sin(a[2]));
}

EulerFrame euler_frame(const Vec3& a) {
  EulerFrame f;
  set_euler_frame(a[0], a[1], a[2], f);
  return f;
}

void set_euler_frame(double psi, double theta, double phi, EulerFrame& f) {
  const double cy = std::cos(psi), sy = std::sin(psi);
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cr = std::cos(phi), sr = std::sin(phi);
  f.A = matrix(cy, sy, ct, st, cr, sr);
  f.cos_theta = ct;
  f.sin_theta = st;
  f.cos_phi = cr;
  f.sin_phi = sr;
  // d/dpsi: (cy, sy) -> (-sy, cy)
  f.dA[0] << -sy * ct, cy * ct, 0.0,                         //
      -sy * st * sr - cy * cr, cy * st * sr - sy * cr, 0.0,  //
      -sy * st * cr + cy * sr, cy * st * cr + sy * sr, 0.0;
  // d/dtheta: (ct, st) -> (-st, ct)
  f.dA[1] << -cy * st, -sy * st, -ct,        //
      cy * ct * sr, sy * ct * sr, -st * sr,  //
      cy * ct * cr, sy * ct * cr, -st * cr;
  // d/dphi: (cr, sr) -> (-sr, cr)
  f.dA[2] << 0.0, 0.0, 0.0,                                     //
      cy * st * cr + sy * sr, sy * st * cr - cy * sr, ct * cr,  //
      -cy * st * sr + sy * cr, -sy * st * sr - cy * cr, -ct * sr;
  // (2.3.5): alpha1 = phid - psid st; alpha2 = psid sr ct + thetad cr; alpha3 = psid cr ct - thetad
  // sr
  f.E << -st, 0.0, 1.0,  //
      sr * ct, cr, 0.0,  //
      cr * ct, -sr, 0.0;
}

Vec3 euler_angles(const Mat3& A) {
  return euler_angles(A(0, 0), A(0, 1), A(0, 2), A(1, 2), A(2, 2));
}

Vec3 euler_rate_bias(const EulerFrame& f, const Vec3& r) {
  // Time derivative of (2.3.5) at fixed angle accelerations (= 0).
  const double ct = f.cos_theta, st = f.sin_theta, cr = f.cos_phi, sr = f.sin_phi;
  const double pd = r[0], td = r[1], fd = r[2];
  return Vec3(-pd * td * ct,                                      //
              pd * (fd * cr * ct - td * sr * st) - td * fd * sr,  //
              pd * (-fd * sr * ct - td * cr * st) - td * fd * cr);
}

}  // namespace hsri3d
