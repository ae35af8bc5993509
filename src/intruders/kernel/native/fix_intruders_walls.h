// fix intruders/walls: the cell's flat walls (planes normal to x, y or z, each a pair lo/hi)
// with the compiled kernel's contact law, in one pass over the atoms where LAMMPS's fix
// wall/gran takes one fix and one sub-model chain per wall pair.  Same forces as fix wall/gran
// granular with the same arguments, by test.
#ifndef INTRUDERS_FIX_WALLS_H
#define INTRUDERS_FIX_WALLS_H

#include "contact_law.h"
#include "fix.h"

namespace LAMMPS_NS {

class FixIntrudersWalls : public Fix {
 public:
  FixIntrudersWalls(class LAMMPS *, int, char **);
  ~FixIntrudersWalls() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  void reset_dt() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

 private:
  static constexpr int MAX_AXES = 3;
  IntrudersKernel::Law law;
  int naxes;
  int axis[MAX_AXES];
  double lo[MAX_AXES], hi[MAX_AXES];
  double dt;
  double **shear;    // per atom, 3 values per wall pair: the tangential displacement (m)
  class Fix *fix_rigid;
  double *mass_rigid;
  int nmax_rigid;
};

}    // namespace LAMMPS_NS

#endif
