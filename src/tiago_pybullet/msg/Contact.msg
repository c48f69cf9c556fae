# A robot contact that began (stamp = sim time), other than with the floor or a grasped/held object.
# position: a contact point in the Gazebo world frame (header.frame_id = "world").
Header header
string model_1
string link_1
string model_2
string link_2
geometry_msgs/Point position
