"""Node A of the original group 06 solution: the pick-and-place mission.

Where to start reading: :mod:`~node_a_mission.mission` (the per-object flow, the seed report's steps). It drives
- policy, pure and unit-tested on fake adapters (tests/unit/node_a): :mod:`~node_a_mission.route` (legs and the way
  back), :mod:`~node_a_mission.side_order`, :mod:`~node_a_mission.table_views` (looks and head sweeps),
  :mod:`~node_a_mission.table_memory`, :mod:`~node_a_mission.pick` (retries, slips, reposition),
  :mod:`~node_a_mission.fetch` (round the table, second round from memory), :mod:`~node_a_mission.placing`,
  :mod:`~node_a_mission.holding`, :mod:`~node_a_mission.recovery`, with geometry in ``reach``, ``place``,
  ``waypoints``, ``cylinders``, ``cylinder_fit`` and ``sectors``;
- ROS I/O in :mod:`node_a_mission.adapters` (one class per concern: navigation, head, camera, detection,
  manipulation, fingers, TF, the human node, the report's topics);
- the record: :mod:`~node_a_mission.mission_log` (phases, retries, progress lines) and
  :mod:`~node_a_mission.report`.
Settings: :mod:`~node_a_mission.settings` (config/mission.yaml).
"""
