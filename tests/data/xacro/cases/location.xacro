<a xmlns:xacro="http://www.ros.org/wiki/xacro">${xacro.print_location()}</a>
