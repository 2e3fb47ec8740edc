<?xml version="1.0" encoding="UTF-8"?>
<edges version="1.9">
    <edge id="E_in" from="E" to="RE" numLanes="1" speed="13.89" width="3.20" priority="1"/>
    <edge id="E_out" from="RE" to="E" numLanes="1" speed="13.89" width="3.20" priority="1"/>
    <edge id="N_in" from="N" to="RN" numLanes="1" speed="13.89" width="3.20" priority="1"/>
    <edge id="N_out" from="RN" to="N" numLanes="1" speed="13.89" width="3.20" priority="1"/>
    <edge id="W_in" from="W" to="RW" numLanes="1" speed="13.89" width="3.20" priority="1"/>
    <edge id="W_out" from="RW" to="W" numLanes="1" speed="13.89" width="3.20" priority="1"/>
    <edge id="S_in" from="S" to="RS" numLanes="1" speed="13.89" width="3.20" priority="1"/>
    <edge id="S_out" from="RS" to="S" numLanes="1" speed="13.89" width="3.20" priority="1"/>
    <edge id="ring_EN" from="RE" to="RN" numLanes="1" speed="8.33" width="3.50" priority="2" shape="20.00,0.00 19.70,3.47 18.79,6.84 17.32,10.00 15.32,12.86 12.86,15.32 10.00,17.32 6.84,18.79 3.47,19.70 0.00,20.00"/>
    <edge id="ring_NW" from="RN" to="RW" numLanes="1" speed="8.33" width="3.50" priority="2" shape="0.00,20.00 -3.47,19.70 -6.84,18.79 -10.00,17.32 -12.86,15.32 -15.32,12.86 -17.32,10.00 -18.79,6.84 -19.70,3.47 -20.00,0.00"/>
    <edge id="ring_WS" from="RW" to="RS" numLanes="1" speed="8.33" width="3.50" priority="2" shape="-20.00,0.00 -19.70,-3.47 -18.79,-6.84 -17.32,-10.00 -15.32,-12.86 -12.86,-15.32 -10.00,-17.32 -6.84,-18.79 -3.47,-19.70 -0.00,-20.00"/>
    <edge id="ring_SE" from="RS" to="RE" numLanes="1" speed="8.33" width="3.50" priority="2" shape="-0.00,-20.00 3.47,-19.70 6.84,-18.79 10.00,-17.32 12.86,-15.32 15.32,-12.86 17.32,-10.00 18.79,-6.84 19.70,-3.47 20.00,-0.00"/>
    <roundabout nodes="RE RN RW RS" edges="ring_EN ring_NW ring_WS ring_SE"/>
</edges>
