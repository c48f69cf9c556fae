# An object held by a robot link (subset of moveit_msgs/AttachedCollisionObject); object.pose is in link_name.
string link_name
CollisionObject object
string[] touch_links
