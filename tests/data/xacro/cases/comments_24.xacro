<a xmlns:xacro="http://www.ros.org/wiki/xacro">
        <xacro:property name="name" value="foo"/>
        <!-- xacro:eval-comments:on --><!-- ${name} --><tag/><!-- ${name} --></a>