<a xmlns:xacro="http://www.ros.org/wiki/xacro">
        <xacro:property name="name" value="foo"/>
        <!-- ${name} --><tag/><!-- ${name} --></a>