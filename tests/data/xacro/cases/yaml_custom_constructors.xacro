
<a xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="values" value="${xacro.load_yaml('constructors.yaml')}"/>
  <values a="${values.a}" b="${values.b}" c="${values.c}"/>
</a>