# robot agent: core (perception pipeline) and node
