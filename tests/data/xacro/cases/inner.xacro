<?xml version="1.0"?>
<defs xmlns:xacro="http://www.ros.org/wiki/xacro">
	<xacro:property name="included" value="inner" />
	<xacro:macro name="included"><inner/></xacro:macro>
</defs>
