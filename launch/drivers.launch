<launch>
  <!-- Drivers that stand on the simulation: the AprilTag detector and move_base_lite (perception/navigation). -->
</launch>
