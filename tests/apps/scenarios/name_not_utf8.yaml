# A name that is not UTF-8 (a lone Latin-1 byte).
name: "café"
