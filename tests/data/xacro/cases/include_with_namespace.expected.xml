
<a>
    <inc1/><inc2/><main var="main" A="2" B="3"/>
</a>