# The scenes the 3D models have never released (the rigid twin, the quartets, the drops), on the
# whole cell's fastest rung at the half mass, on the reference's committed beds (standalone): do
# they run, come to rest and stay inside the overlap guard before the main job moves to 3D?
# `snakemake --cores 2 --configfile=configs/scenes_3d_probe.yaml -- \
#    results/slab_coarse_wide_E5M_s8_m0p5/runs/drop_4x/seed1.nc` (one run each, ~500 CPU s).
# drop_4x carries no model of its own here: whether E = 5 MPa holds its weight is the question.
seeds: [1]
study:
  models: [slab_coarse_wide_E5M_s8_m0p5]
  scenes: [rigid_twin, quartet_horizontal, quartet_vertical, drop_1x, drop_4x]
model_files: [models/2d.yaml, models/ladder_2dn.yaml, models/slab.yaml]
scenes:
  rigid_twin:
    {kind: row, count: 2, x0_m: 0.0, rigid: true, labels: [NearRTwin, FarRTwin]}
  quartet_horizontal:
    {kind: row, count: 4, x0_m: 0.0, labels: [H1, H2, H3, H4]}
  quartet_vertical:
    {kind: column, count: 4, x0_m: 0.0, labels: [V1, V2, V3, V4]}
  drop_1x:
    {kind: single, x0_m: 0.0, height_m: 0.1125, labels: [Drop1x]}
  drop_4x:
    {kind: single, x0_m: 0.0, height_m: 0.1125, density_factor: 4.0, labels: [Drop4x]}
