// state_relay: publishes each tiago_pybullet/SimState that sim_node's loop writes (one message per tick, on ~input)
// as the TIAGo drivers' topics: /clock when the tick carries it, /joint_states, the base's odometry, and the
// odom -> base_footprint transform on /tf.
//
// Why a relay: sim_node's Python loop is the simulation's critical path, and every loopback write it makes costs it
// ~70 us of a syscall plus a wake-up of the reader, which on two cores often takes the loop's core. Writing one
// message per tick to this node, instead of one per topic and subscriber (~8 per tick in the mission), keeps that
// cost out of the loop; the fan-out runs here, in roscpp's threads.
#include <string>

#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_msgs/TFMessage.h>
#include <tiago_pybullet/SimState.h>

namespace
{
constexpr int QUEUE = 10;  // messages; ticks come at 60 Hz of sim time, up to ~1 kHz of wall time

class StateRelay
{
public:
  StateRelay(ros::NodeHandle& nh, const std::string& input)
    : clock_(nh.advertise<rosgraph_msgs::Clock>("/clock", QUEUE))
    , joints_(nh.advertise<sensor_msgs::JointState>("/joint_states", QUEUE))
    , odometry_(nh.advertise<nav_msgs::Odometry>("/mobile_base_controller/odom", QUEUE))
    , tf_(nh.advertise<tf2_msgs::TFMessage>("/tf", QUEUE))
    , state_(nh.subscribe(input, QUEUE, &StateRelay::relay, this, ros::TransportHints().tcpNoDelay()))
  {
  }

private:
  void relay(const tiago_pybullet::SimState::ConstPtr& state)
  {
    if (state->clock_due)
    {
      rosgraph_msgs::Clock clock;
      clock.clock = state->joint_state.header.stamp;
      clock_.publish(clock);
    }
    joints_.publish(state->joint_state);
    const nav_msgs::Odometry& odom = state->odometry;
    odometry_.publish(odom);
    geometry_msgs::TransformStamped base;
    base.header = odom.header;
    base.child_frame_id = odom.child_frame_id;
    base.transform.translation.x = odom.pose.pose.position.x;
    base.transform.translation.y = odom.pose.pose.position.y;
    base.transform.translation.z = odom.pose.pose.position.z;
    base.transform.rotation = odom.pose.pose.orientation;
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(base);
    tf_.publish(tf);
  }

  ros::Publisher clock_, joints_, odometry_, tf_;
  ros::Subscriber state_;
};
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "state_relay");
  ros::NodeHandle nh;
  std::string input;
  ros::param::param<std::string>("~input", input, "/sim/state");
  StateRelay relay(nh, input);
  ROS_INFO("state_relay: %s -> /clock, /joint_states, /mobile_base_controller/odom, /tf", input.c_str());
  ros::spin();
  return 0;
}
