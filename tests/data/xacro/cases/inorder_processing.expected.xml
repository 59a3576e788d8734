
<xml>
  <a foo="1 1.0"/>
  <b bar="2 2.0"/>
</xml>
