print(1)
if TRUE then exit(3) endif
print(2)
