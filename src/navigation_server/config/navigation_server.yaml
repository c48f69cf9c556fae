# navigation_server (/move_detect). launch/navigation_server.launch loads this file into the node's private namespace
# (rosparam get /navigation_server); navigation_server/settings.py lists what each key accepts.

# Frame of the goals (an empty frame_id means this one) and of the obstacles_map result.
global_frame: map
# The robot's base frame (the reached_pose result is its pose in global_frame).
robot_frame: base_footprint
# Scans averaged on arrival, taken while the base stands still: one TiM571 scan (noise sigma 0.06 m) fits the 0.21 m
# cylinders ~5 cm too small; the mean of 20 fits them within 2 cm (move_detect.test).
scans: 20
# How long to wait for those scans (s, sim time).
scan_timeout: 10.0
# How long a goal waits for /move_base to be available (s, sim time).
move_base_timeout: 10.0
# Clustering and circle fitting of the scan (navigation_server/circles.py), in the laser frame:
circles:
  jump: 0.15               # m: a range step larger than jump + jump_per_m x range between neighbour beams starts a
  jump_per_m: 0.05         #    new cluster (m per m of range: far beams are farther apart)
  min_points: 6            # a cluster of fewer beams is not fitted
  r_min: 0.05              # m: accepted circle radii (the students' range, around the 0.21 m cylinders)
  r_max: 0.35              # m
  residual_factor: 1.6     # a fit is kept when its RMS residual is below residual_floor + residual_factor x the
  residual_floor: 0.01     # m   noise estimated from the scan itself
  max_splits: 3            # a cluster one circle does not explain (touching cylinders) is split at most this deep
