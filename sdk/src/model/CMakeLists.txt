# sources of sdk/src/model
