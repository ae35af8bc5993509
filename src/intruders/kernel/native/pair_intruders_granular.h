// pair_style intruders/granular: the project's contact law (Hertz with material constants,
// Tsuji or restitution damping, Mindlin tangential with history and a Coulomb cap), compiled
// for this one law instead of pair granular's per-contact sub-model dispatch.  Written for this
// project; see intruders/kernel/native/__init__.py for what it must equal and how it is tested.
#ifndef INTRUDERS_PAIR_GRANULAR_H
#define INTRUDERS_PAIR_GRANULAR_H

#include "pair.h"

#include <vector>

namespace LAMMPS_NS {

class FixIntrudersHistory;

class PairIntrudersGranular : public Pair {
 public:
  PairIntrudersGranular(class LAMMPS *);
  ~PairIntrudersGranular() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

  // list-aligned contact history <-> the companion fix's per-atom store
  void store_history();
  void load_history();

  static constexpr const char *HISTORY_FIX_ID = "INTRUDERS_CONTACT_HISTORY";

 private:
  void allocate();

  // per type pair: as given (E Pa, restitution, Poisson ratio, tangential kt or -1 for NULL,
  // tangential damping ratio, friction, damping kind), and derived (Hertz k, Mindlin kt, damping)
  double **youngs, **restitution, **poisson, **kt_given, **xt, **mu;
  int **damping_kind;
  double **kn, **kt, **damp;

  double *onerad_dynamic, *onerad_frozen, *maxrad_dynamic, *maxrad_frozen;
  class Fix *fix_rigid;
  double *mass_rigid;
  int nmax;
  int freeze_group_bit;

  FixIntrudersHistory *history;
  bool list_holds_history;     // the list-aligned arrays hold the current history
  bigint loaded_at_build;      // neighbor->ncalls when the list-aligned arrays were filled
  std::vector<int> first;      // offset of each ilist entry's neighbours
  std::vector<int> touching;   // 1 where the pair is in contact
  std::vector<double> shear;   // 3 per pair: Mindlin's tangential displacement (m)
};

}    // namespace LAMMPS_NS

#endif
