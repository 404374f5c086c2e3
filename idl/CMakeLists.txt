# idl: fastddsgen-generated types (see the dds work package)
