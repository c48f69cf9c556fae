# OMPL planner configurations, loaded into /move_group (MoveIt's layout), limited to the geometric planners that
# moveit_lite runs. moveit_lite reads each configuration's type and, for the default configuration, its range;
# the other OMPL parameters keep OMPL's defaults. set_planner_id takes these names (or OMPL class names).
planner_configs:
  RRTConnectkConfigDefault:
    type: geometric::RRTConnect
    # Longest motion added to a tree (rad/m, joint space); 0.0: OMPL's choice, 20 % of the joint space's extent.
    # moveit_lite applies the default configuration's range to whichever planner runs.
    range: 0.0
  RRTkConfigDefault:
    type: geometric::RRT
  RRTstarkConfigDefault:
    type: geometric::RRTstar
  PRMkConfigDefault:
    type: geometric::PRM
  PRMstarkConfigDefault:
    type: geometric::PRMstar
  KPIECEkConfigDefault:
    type: geometric::KPIECE
  BKPIECEkConfigDefault:
    type: geometric::BKPIECE
  LBKPIECEkConfigDefault:
    type: geometric::LBKPIECE
  FMTkConfigDefault:
    type: geometric::FMT
  BFMTkConfigDefault:
    type: geometric::BFMT

# Per group: the configuration a request without a planner id uses (the same for every group: moveit_lite has one
# default) and the configurations offered. Motions are checked every planning/check_resolution (moveit_lite.yaml)
# instead of MoveIt's longest_valid_segment_fraction.
arm:
  default_planner_config: RRTConnectkConfigDefault
  planner_configs: [RRTConnectkConfigDefault, RRTkConfigDefault, RRTstarkConfigDefault, PRMkConfigDefault,
                    PRMstarkConfigDefault, KPIECEkConfigDefault, BKPIECEkConfigDefault, LBKPIECEkConfigDefault,
                    FMTkConfigDefault, BFMTkConfigDefault]
arm_torso:
  default_planner_config: RRTConnectkConfigDefault
  planner_configs: [RRTConnectkConfigDefault, RRTkConfigDefault, RRTstarkConfigDefault, PRMkConfigDefault,
                    PRMstarkConfigDefault, KPIECEkConfigDefault, BKPIECEkConfigDefault, LBKPIECEkConfigDefault,
                    FMTkConfigDefault, BFMTkConfigDefault]
gripper:
  default_planner_config: RRTConnectkConfigDefault
  planner_configs: [RRTConnectkConfigDefault, RRTkConfigDefault, RRTstarkConfigDefault, PRMkConfigDefault,
                    PRMstarkConfigDefault, KPIECEkConfigDefault, BKPIECEkConfigDefault, LBKPIECEkConfigDefault,
                    FMTkConfigDefault, BFMTkConfigDefault]
