void draw(void);
void key(unsigned char k, int x, int y);
