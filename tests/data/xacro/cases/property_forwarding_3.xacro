<a xmlns:xacro="http://www.ros.org/wiki/xacro">
        <xacro:property name="arg" value="42"/>
        <xacro:macro name="foo" params="arg:=^|6">${arg}</xacro:macro>
        <xacro:foo/>
        </a>