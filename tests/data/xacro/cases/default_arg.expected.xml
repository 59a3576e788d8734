
<robot>
  <link name="my_link">
    <origin xyz="0 0 2"/>
  </link>
</robot>