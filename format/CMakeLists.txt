# The bitstream: byte I/O, checksums, container and chunks. Standard library only.
semiwave_module(semiwave_format .)
