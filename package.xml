<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>deploy_planner</name>
  <version>0.1.0</version>
  <description>Plans how one deployer vehicle (upper stage or orbital tug) releases many satellites onto their own orbits: release order and transfer strategy on the Pareto front of propellant against mission duration, published as a dated release timeline.</description>
  <maintainer email="deploy-planner@example.invalid">deploy_planner developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
