<?xml version="1.0" encoding="UTF-8"?>
<edges version="1.9">
    <edge id="eb0" from="W" to="J1" numLanes="2" speed="13.89" width="3.30" priority="3"/>
    <edge id="wb0" from="J1" to="W" numLanes="2" speed="13.89" width="3.30" priority="3"/>
    <edge id="eb1" from="J1" to="J2" numLanes="2" speed="13.89" width="3.30" priority="3"/>
    <edge id="wb1" from="J2" to="J1" numLanes="2" speed="13.89" width="3.30" priority="3"/>
    <edge id="eb2" from="J2" to="J3" numLanes="2" speed="13.89" width="3.30" priority="3"/>
    <edge id="wb2" from="J3" to="J2" numLanes="2" speed="13.89" width="3.30" priority="3"/>
    <edge id="eb3" from="J3" to="E" numLanes="2" speed="13.89" width="3.30" priority="3"/>
    <edge id="wb3" from="E" to="J3" numLanes="2" speed="13.89" width="3.30" priority="3"/>
    <edge id="n1_in" from="N1" to="J1" numLanes="1" speed="11.11" width="3.20" priority="1"/>
    <edge id="n1_out" from="J1" to="N1" numLanes="1" speed="11.11" width="3.20" priority="1"/>
    <edge id="s1_in" from="S1" to="J1" numLanes="1" speed="11.11" width="3.20" priority="1"/>
    <edge id="s1_out" from="J1" to="S1" numLanes="1" speed="11.11" width="3.20" priority="1"/>
    <edge id="n2_in" from="N2" to="J2" numLanes="1" speed="11.11" width="3.20" priority="1"/>
    <edge id="n2_out" from="J2" to="N2" numLanes="1" speed="11.11" width="3.20" priority="1"/>
    <edge id="s2_in" from="S2" to="J2" numLanes="1" speed="11.11" width="3.20" priority="1"/>
    <edge id="s2_out" from="J2" to="S2" numLanes="1" speed="11.11" width="3.20" priority="1"/>
    <edge id="s3_in" from="S3" to="J3" numLanes="1" speed="11.11" width="3.20" priority="1"/>
    <edge id="s3_out" from="J3" to="S3" numLanes="1" speed="11.11" width="3.20" priority="1"/>
</edges>
