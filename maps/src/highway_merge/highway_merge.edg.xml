<?xml version="1.0" encoding="UTF-8"?>
<edges version="1.9">
    <edge id="hw0" from="H0" to="H1" speed="27.80" width="3.50" priority="5" spreadType="right" numLanes="2"/>
    <edge id="hw1" from="H1" to="H2" speed="27.80" width="3.50" priority="5" spreadType="right" numLanes="3">
        <lane index="0" acceleration="true"/>
    </edge>
    <edge id="hw2" from="H2" to="H3" speed="27.80" width="3.50" priority="5" spreadType="right" numLanes="2"/>
    <edge id="ramp" from="R0" to="H1" numLanes="1" speed="22.22" width="3.50" priority="2" shape="230.00,-80.00 252.00,-66.13 274.00,-53.72 296.00,-42.77 318.00,-33.28 340.00,-25.25 362.00,-18.68 384.00,-13.57 406.00,-9.92 428.00,-7.73 450.00,-7.00"/>
</edges>
