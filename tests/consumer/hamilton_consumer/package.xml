<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>hamilton_consumer</name>
  <version>0.1.0</version>
  <description>A downstream colcon package of hamilton, built by hamilton's CI in a temporary workspace.</description>
  <maintainer email="dev@hamilton.invalid">hamilton developers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>
  <depend>hamilton</depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
