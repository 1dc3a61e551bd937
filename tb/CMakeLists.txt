# tb: filled in by the kernel / co-simulation work
