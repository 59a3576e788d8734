
<a>
  float=2.23 int=124 string=1_2_3
</a>