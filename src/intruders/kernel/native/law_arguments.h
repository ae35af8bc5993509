// The contact law's arguments as pair_coeff and fix intruders/walls take them (pair granular's
// syntax for the one law the kernel holds), and the damping coefficient each gives.
#ifndef INTRUDERS_LAW_ARGUMENTS_H
#define INTRUDERS_LAW_ARGUMENTS_H

namespace LAMMPS_NS {
class LAMMPS;
}

namespace IntrudersKernel {

enum Damping { TSUJI = 0, COEFF_RESTITUTION = 1 };

struct LawArguments {
  double youngs_Pa;       // E
  double restitution;     // e
  double poisson;         // nu
  double kt_given;        // Mindlin's k_t (Pa), or -1 for NULL: from E and nu
  double xt;              // tangential damping over normal
  double mu;              // Coulomb friction
  int damping;            // Damping
  int next;               // the first argument after the law
};

// hertz/material E e nu tangential mindlin KT|NULL XT MU damping tsuji|coeff_restitution,
// from arg[first]; stops at the end or, for the walls, at a plane keyword (xplane, ...).
// Anything else is refused naming ``who`` and the word.
LawArguments parse_law(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg, int first, const char *who,
                       bool stop_at_planes);

// beta of eta = beta sqrt(m* F_n / delta) for the restitution e
double damping_coefficient(int damping, double restitution);

}    // namespace IntrudersKernel

#endif
