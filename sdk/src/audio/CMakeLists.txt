# sources of sdk/src/audio
