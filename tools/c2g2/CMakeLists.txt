# the c2g2 command line
