# comment only line
z := 1e3 # trailing
w := .25E-1
print(z, w)
