# One contact point found by the collision checker.

# Frame of position and normal.
Header header

# Location of the contact.
geometry_msgs/Point position

# Unit normal at the contact.
geometry_msgs/Vector3 normal

# Penetration depth in metres.
float64 depth

# Names of the two bodies in contact and what kind each one is
# (one of the body type constants below).
string contact_body_1
uint32 body_type_1

string contact_body_2
uint32 body_type_2

uint32 ROBOT_LINK=0
uint32 WORLD_OBJECT=1
uint32 ROBOT_ATTACHED=2
