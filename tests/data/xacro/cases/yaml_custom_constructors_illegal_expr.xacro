
<a xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:property name="values" value="${xacro.load_yaml(constructors_bad2.yaml)}"/>
  <values a="${values.a}" />
</a>