<?xml version="1.0" encoding="UTF-8"?>
<edges version="1.9">
    <edge id="a_e" from="P0" to="P1" numLanes="1" speed="13.89" width="3.20" priority="3" sidewalkWidth="2.00"/>
    <edge id="a_w" from="P1" to="P0" numLanes="1" speed="13.89" width="3.20" priority="3" sidewalkWidth="2.00"/>
    <edge id="b_e" from="P1" to="P2" numLanes="1" speed="13.89" width="3.20" priority="3" sidewalkWidth="2.00"/>
    <edge id="b_w" from="P2" to="P1" numLanes="1" speed="13.89" width="3.20" priority="3" sidewalkWidth="2.00"/>
    <edge id="c_e" from="P2" to="P3" numLanes="1" speed="13.89" width="3.20" priority="3" sidewalkWidth="2.00"/>
    <edge id="c_w" from="P3" to="P2" numLanes="1" speed="13.89" width="3.20" priority="3" sidewalkWidth="2.00"/>
    <edge id="n_in" from="PN" to="P1" numLanes="1" speed="11.11" width="3.20" priority="1" sidewalkWidth="2.00"/>
    <edge id="n_out" from="P1" to="PN" numLanes="1" speed="11.11" width="3.20" priority="1" sidewalkWidth="2.00"/>
    <edge id="s_in" from="PS" to="P1" numLanes="1" speed="11.11" width="3.20" priority="1" sidewalkWidth="2.00"/>
    <edge id="s_out" from="P1" to="PS" numLanes="1" speed="11.11" width="3.20" priority="1" sidewalkWidth="2.00"/>
</edges>
