<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>tlp_tether_sim</name>
  <version>0.1.0</version>
  <description>
    Real-time simulator of a Tension Leg Platform tether (Gadagi and Benaroya, J. Sound Vib. 293,
    2006): nonlinear coupled axial/transverse beam under end tension with Morison wave loads from a
    Pierson-Moskowitz sea, as ROS 2 simulator and controller nodes.
  </description>
  <maintainer email="maintainers@tlp-tether-sim.org">tlp_tether_sim maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-numba</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- rosbags (recorder, bag reading and repair): a pip rosdep key -->
  <exec_depend>python3-rosbags-pip</exec_depend>
  <!-- rainflow (fatigue) and threadpoolctl (one BLAS thread for the model's small
       factorisations) have no rosdep key: the README's workspace section installs them -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
