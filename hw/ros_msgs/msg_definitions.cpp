// Message definitions (field lists of the ROS 1 .msg files, comments left out: they do not enter the
// md5sum) and the bag types built from them: full text with dependencies, md5sum by RosMd5.
#include <map>
#include <set>
#include <vector>

#include "hw/ros_msgs/messages.hpp"
#include "hw/ros_msgs/ros_md5.hpp"

namespace mwf::ros_msgs {
namespace {

struct Def {
  std::string text;
  std::vector<std::string> deps;  // direct message-type dependencies, in field order
};

const std::map<std::string, Def>& Defs() {
  static const std::map<std::string, Def> d{
      {"std_msgs/Header", {"uint32 seq\ntime stamp\nstring frame_id\n", {}}},
      {"geometry_msgs/Point", {"float64 x\nfloat64 y\nfloat64 z\n", {}}},
      {"geometry_msgs/Vector3", {"float64 x\nfloat64 y\nfloat64 z\n", {}}},
      {"geometry_msgs/Quaternion", {"float64 x\nfloat64 y\nfloat64 z\nfloat64 w\n", {}}},
      {"geometry_msgs/Pose",
       {"Point position\nQuaternion orientation\n", {"geometry_msgs/Point", "geometry_msgs/Quaternion"}}},
      {"geometry_msgs/PoseArray", {"Header header\nPose[] poses\n", {"std_msgs/Header", "geometry_msgs/Pose"}}},
      {"geometry_msgs/Transform",
       {"Vector3 translation\nQuaternion rotation\n", {"geometry_msgs/Vector3", "geometry_msgs/Quaternion"}}},
      {"geometry_msgs/TransformStamped",
       {"Header header\nstring child_frame_id\nTransform transform\n", {"std_msgs/Header", "geometry_msgs/Transform"}}},
      {"tf2_msgs/TFMessage", {"geometry_msgs/TransformStamped[] transforms\n", {"geometry_msgs/TransformStamped"}}},
      {"geometry_msgs/Twist", {"Vector3 linear\nVector3 angular\n", {"geometry_msgs/Vector3"}}},
      {"geometry_msgs/PoseWithCovariance", {"Pose pose\nfloat64[36] covariance\n", {"geometry_msgs/Pose"}}},
      {"geometry_msgs/TwistWithCovariance", {"Twist twist\nfloat64[36] covariance\n", {"geometry_msgs/Twist"}}},
      {"nav_msgs/Odometry",
       {"Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
        "geometry_msgs/TwistWithCovariance twist\n",
        {"std_msgs/Header", "geometry_msgs/PoseWithCovariance", "geometry_msgs/TwistWithCovariance"}}},
      {"sensor_msgs/LaserScan",
       {"Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\nfloat32 time_increment\n"
        "float32 scan_time\nfloat32 range_min\nfloat32 range_max\nfloat32[] ranges\nfloat32[] intensities\n",
        {"std_msgs/Header"}}},
      {"leg_tracker/Person", {"geometry_msgs/Pose pose\nuint32 id\n", {"geometry_msgs/Pose"}}},
      {"leg_tracker/PersonArray", {"Header header\nPerson[] people\n", {"std_msgs/Header", "leg_tracker/Person"}}},
      {"mwf_msgs/BeamLabels",
       {"Header header\nuint8 NOTHING=0\nuint8 STATIC=1\nuint8 PERSON=2\nuint8[] kind\nuint32[] person_id\nint8[] leg\n",
        {"std_msgs/Header"}}},
  };
  return d;
}

void CollectDeps(const std::string& type, std::vector<std::string>& order, std::set<std::string>& seen) {
  for (const std::string& dep : Defs().at(type).deps) {
    if (!seen.insert(dep).second) continue;
    order.push_back(dep);
    CollectDeps(dep, order, seen);
  }
}

// The full definition as genmsg concatenates it: main text, then each dependency depth-first.
rosbag::MessageType Build(const std::string& type) {
  std::string full = Defs().at(type).text;
  std::vector<std::string> order;
  std::set<std::string> seen;
  CollectDeps(type, order, seen);
  for (const std::string& dep : order) {
    full += "\n" + std::string(80, '=') + "\nMSG: " + dep + "\n" + Defs().at(dep).text;
  }
  return {type, RosMd5(type, full), full};
}

}  // namespace

const rosbag::MessageType& HeaderType() {
  static const rosbag::MessageType t = Build("std_msgs/Header");
  return t;
}
const rosbag::MessageType& LaserScanType() {
  static const rosbag::MessageType t = Build("sensor_msgs/LaserScan");
  return t;
}
const rosbag::MessageType& PoseArrayType() {
  static const rosbag::MessageType t = Build("geometry_msgs/PoseArray");
  return t;
}
const rosbag::MessageType& TFMessageType() {
  static const rosbag::MessageType t = Build("tf2_msgs/TFMessage");
  return t;
}
const rosbag::MessageType& TwistType() {
  static const rosbag::MessageType t = Build("geometry_msgs/Twist");
  return t;
}
const rosbag::MessageType& OdometryType() {
  static const rosbag::MessageType t = Build("nav_msgs/Odometry");
  return t;
}
const rosbag::MessageType& PersonType() {
  static const rosbag::MessageType t = Build("leg_tracker/Person");
  return t;
}
const rosbag::MessageType& PersonArrayType() {
  static const rosbag::MessageType t = Build("leg_tracker/PersonArray");
  return t;
}

const rosbag::MessageType& BeamLabelsType() {
  static const rosbag::MessageType t = Build("mwf_msgs/BeamLabels");
  return t;
}

}  // namespace mwf::ros_msgs
