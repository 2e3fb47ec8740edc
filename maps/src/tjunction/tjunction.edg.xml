<?xml version="1.0" encoding="UTF-8"?>
<edges version="1.9">
    <edge id="W2J" from="W" to="J" numLanes="1" speed="13.89" width="3.20" priority="3"/>
    <edge id="J2W" from="J" to="W" numLanes="1" speed="13.89" width="3.20" priority="3"/>
    <edge id="J2E" from="J" to="E" numLanes="1" speed="13.89" width="3.20" priority="3"/>
    <edge id="E2J" from="E" to="J" numLanes="1" speed="13.89" width="3.20" priority="3"/>
    <edge id="S2J" from="S" to="J" numLanes="1" speed="11.11" width="3.20" priority="1"/>
    <edge id="J2S" from="J" to="S" numLanes="1" speed="11.11" width="3.20" priority="1"/>
</edges>
