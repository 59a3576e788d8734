a: !radians os.system('clear')
