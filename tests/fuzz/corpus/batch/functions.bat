print(sqrt 2, " ", ln 10, " ", log 1000, " ", - sqrt 9 + 1)
