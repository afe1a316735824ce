# sources of sdk/src/motion
