# Ordered segments to plan as one continuous motion.
MotionSequenceItem[] items
