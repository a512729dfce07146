namespace topmod {}
