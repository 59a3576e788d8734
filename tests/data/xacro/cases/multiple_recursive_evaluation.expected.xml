
<robot>
  <answer product="6"/>
</robot>