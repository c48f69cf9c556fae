# A planning pipeline and the planners it offers.
string name
string pipeline_id
string[] planner_ids
