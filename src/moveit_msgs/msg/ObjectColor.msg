# Display colour of a named link or object.
string id
std_msgs/ColorRGBA color
