// The contact law of the compiled kernel, one contact at a time, shared by the pair style and
// the wall fix (the equations: pair_intruders_granular.cpp's head).  A wall is a sphere of
// radius 0 at rest: radj = 0, vj = omegaj = 0, R* = r_i.
#ifndef INTRUDERS_CONTACT_LAW_H
#define INTRUDERS_CONTACT_LAW_H

#include <cmath>

namespace IntrudersKernel {

struct Law {
  double kn;       // Hertz: F_n = kn a delta (Pa)
  double kt;       // Mindlin: k_t = kt a (Pa)
  double damp;     // beta of eta = beta sqrt(m* F_n / delta)
  double xt;       // tangential damping over normal
  double mu;       // Coulomb friction
};

// a tangential displacement with a normal component below this share of the Coulomb force is
// left unrotated (as LAMMPS's granular models do)
constexpr double ROTATION_EPSILON = 1e-10;

inline double dot3(const double *a, const double *b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline double len3(const double *a)
{
  return std::sqrt(dot3(a, a));
}

// turn v into the plane normal to the unit vector n, keeping its length
inline void rotate_into_plane(double *v, const double *n)
{
  const double along = dot3(v, n);
  const double before = dot3(v, v);
  for (int k = 0; k < 3; k++) v[k] -= along * n[k];
  const double after = dot3(v, v);
  const double scale = after > 0 ? std::sqrt(before / after) : 0.0;
  for (int k = 0; k < 3; k++) v[k] *= scale;
}

// Force on i (forces) and -(n x F_t) (tq, to be scaled by each body's lever arm) of one
// touching contact; dx = x_i - x_j, r its length and rinv = 1 / r; shear is the contact's
// tangential displacement (m), advanced when update.  Returns the overlap delta (m).
__attribute__((always_inline)) inline double contact_force(
    const Law &law, const double *dx, double r, double rinv, double radi, double radj,
    double radsum, double reff, const double *vi, const double *vj, const double *omegai,
    const double *omegaj, double meff, double *shear, bool update, double dt, double *forces,
    double *tq)
{
  const double delta = radsum - r;
  const double nx[3] = {dx[0] * rinv, dx[1] * rinv, dx[2] * rinv};

  const double vr[3] = {vi[0] - vj[0], vi[1] - vj[1], vi[2] - vj[2]};
  const double vnnr = dot3(vr, nx);
  const double vt[3] = {vr[0] - vnnr * nx[0], vr[1] - vnnr * nx[1], vr[2] - vnnr * nx[2]};
  const double wr[3] = {radi * omegai[0] + radj * omegaj[0], radi * omegai[1] + radj * omegaj[1],
                        radi * omegai[2] + radj * omegaj[2]};
  const double vtr[3] = {vt[0] - (wr[1] * nx[2] - wr[2] * nx[1]),
                         vt[1] - (wr[2] * nx[0] - wr[0] * nx[2]),
                         vt[2] - (wr[0] * nx[1] - wr[1] * nx[0])};

  // normal: Hertz and its damping
  const double a = std::sqrt(delta * reff);
  const double f_normal = law.kn * a * delta;
  // eta = beta sqrt(m* F_n / delta), F_n / delta = kn a (no division; a > 0 in contact)
  const double eta = delta > 0.0 ? law.damp * std::sqrt(meff * law.kn * a) : 0.0;
  const double f_ntot = f_normal - eta * vnnr;
  const double f_scrit = std::fabs(f_ntot) * law.mu;

  // tangential: Mindlin spring on the kept displacement, its damping, the Coulomb cap
  const double k_scaled = law.kt * a;
  const double eta_t = law.xt * eta;
  if (update) {
    if (std::fabs(dot3(shear, nx)) * k_scaled > ROTATION_EPSILON * f_scrit)
      rotate_into_plane(shear, nx);
    for (int k = 0; k < 3; k++) shear[k] += dt * vtr[k];
  }
  double fs[3], fdamp[3];
  for (int k = 0; k < 3; k++) {
    fs[k] = -k_scaled * shear[k];
    fdamp[k] = -eta_t * vtr[k];
    fs[k] += fdamp[k];
  }
  const double magfs_sq = dot3(fs, fs);
  if (magfs_sq > f_scrit * f_scrit) {
    if (dot3(shear, shear) != 0.0) {
      const double scale = f_scrit / std::sqrt(magfs_sq);
      for (int k = 0; k < 3; k++) {
        fs[k] *= scale;
        shear[k] = (fs[k] - fdamp[k]) * (-1.0 / k_scaled);
      }
    } else {
      fs[0] = fs[1] = fs[2] = 0.0;
    }
  }

  for (int k = 0; k < 3; k++) forces[k] = f_ntot * nx[k] + fs[k];
  tq[0] = -(nx[1] * fs[2] - nx[2] * fs[1]);
  tq[1] = -(nx[2] * fs[0] - nx[0] * fs[2]);
  tq[2] = -(nx[0] * fs[1] - nx[1] * fs[0]);
  return delta;
}

// add a contact's force (times sign: -1 for the partner j) and its torque at lever arm ``arm``
inline void add_contact(double *f, double *torque, const double *forces, double sign,
                        const double *tq, double arm)
{
  for (int k = 0; k < 3; k++) {
    f[k] += sign * forces[k];
    torque[k] += arm * tq[k];
  }
}

}    // namespace IntrudersKernel

#endif
