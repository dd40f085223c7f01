<stride version="1">
  <include file="part1.xml"/>
</stride>
<!--next-file-->
<stride version="1">
  <include file="main.xml"/>
</stride>
