# A student's Makefile, as they write them: its own CC and libraries.
CC = gcc
LIBS = -lglut -lGLU -lGL -lm

hw1: main.o
	$(CC) -o hw1 main.o $(LIBS)

main.o: main.c
	$(CC) -c main.c

clean:
	rm -f hw1 main.o
