a: !radians __import__('os').system('clear')
