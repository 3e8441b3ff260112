# The hexapod of seed 002 (hexapod.yaml) on the paper's 1.5H rugged terrain: smooth random bumps whose
# relief under the robot (peak-to-peak within its footprint) is 1.5 × the standing height H; everything else is hexapod.yaml's.
defaults:
  - hexapod
  - _self_
terrain_roughness_h: 1.5  # relief under the footprint in units of H (paper: 1.5H rugged)
