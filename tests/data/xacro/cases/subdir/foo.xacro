<a xmlns:xacro="http://www.ros.org/xacro">
    <xacro:foo/>
</a>
