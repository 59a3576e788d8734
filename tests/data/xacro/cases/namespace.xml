<a xmlns:xacro="http://www.ros.org/xacro" xmlns:b="http://www.ros.org/b" />
