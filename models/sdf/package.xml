<?xml version="1.0"?>
<package format="2">
  <name>kitchen_planner</name>
  <version>0.1.0</version>
  <description>SDFormat models and kitchen layouts (model directives) for kitchen_planner.</description>
  <maintainer email="kitchen-planner@example.invalid">kitchen_planner</maintainer>
  <license>BSD-3-Clause</license>
</package>
