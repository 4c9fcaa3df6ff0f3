<?xml version="1.0"?>
<routes>
  <vehicle id="v" depart="0"/>
</routes>
