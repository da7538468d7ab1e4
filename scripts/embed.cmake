# Writes the bytes of IN as a comma-separated list of hex literals to OUT, for #include
# inside a char array initialiser.
file(READ "${IN}" hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
file(WRITE "${OUT}" "${bytes}\n")
