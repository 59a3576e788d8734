
<robot>
  <answer f="88.2"/>
</robot>