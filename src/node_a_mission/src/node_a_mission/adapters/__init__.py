"""Node A's ROS I/O, one small class per concern (navigation, head, camera, detection, manipulation, fingers, TF,
the human node, the report's topics). The mission's policy modules take these in their constructors, so unit tests
drive the policy with scripted fakes of the same methods."""
