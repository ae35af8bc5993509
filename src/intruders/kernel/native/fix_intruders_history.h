// fix intruders/history: per-atom store of the contact history of pair intruders/granular,
// keyed by the partner's atom tag, that follows atoms through sorting, exchange between ranks,
// deletion and restart files.  Between neighbour-list builds the pair keeps the history aligned
// with its list; this fix takes it back before atoms move (pre_exchange, post_run).
#ifndef INTRUDERS_FIX_HISTORY_H
#define INTRUDERS_FIX_HISTORY_H

#include "fix.h"

namespace LAMMPS_NS {

class FixIntrudersHistory : public Fix {
 public:
  // most contacts one atom may carry (a grain has about 12; an intruder atom fewer)
  static constexpr int MAX_PARTNERS = 32;
  static constexpr int VALUES = 3;

  FixIntrudersHistory(class LAMMPS *, int, char **);
  ~FixIntrudersHistory() override;
  int setmask() override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  void min_pre_exchange() override;
  void post_run() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  void clear_local(int nlocal);
  void add(int i, tagint partner, const double *values, double sign);
  const double *find(int i, tagint partner) const;

  class PairIntrudersGranular *pair;
  int *npartner;
  tagint **partner;
  double **values;

 private:
  int grown;    // slots whose npartner has been initialised
};

}    // namespace LAMMPS_NS

#endif
