<?xml version="1.0" encoding="UTF-8"?>
<nodes version="1.9">
    <node id="R0" x="0.00" y="0.00" type="priority"/>
    <node id="R1" x="370.00" y="-11.90" type="priority"/>
    <node id="R2" x="740.00" y="50.23" type="priority"/>
    <node id="R3" x="1100.00" y="-72.00" type="priority"/>
</nodes>
