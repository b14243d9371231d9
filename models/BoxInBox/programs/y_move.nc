(Scenario 2 of the VMT paper, sect. 5.1.2: the quickest 100 mm move along Y)
G21 G90 G17
G1 Y100 F60000
M30
