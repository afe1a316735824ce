# sources of sdk/src/sampler
