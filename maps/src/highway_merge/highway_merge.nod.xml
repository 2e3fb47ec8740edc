<?xml version="1.0" encoding="UTF-8"?>
<nodes version="1.9">
    <node id="H0" x="0.00" y="0.00" type="priority"/>
    <node id="H1" x="450.00" y="0.00" type="priority"/>
    <node id="H2" x="700.00" y="0.00" type="priority"/>
    <node id="H3" x="1000.00" y="0.00" type="priority"/>
    <node id="R0" x="230.00" y="-80.00" type="priority"/>
</nodes>
