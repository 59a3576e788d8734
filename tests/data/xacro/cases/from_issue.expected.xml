
<robot>
  <link name="my_link">
    <origin xyz="0 0 21.0"/>
  </link>
</robot>